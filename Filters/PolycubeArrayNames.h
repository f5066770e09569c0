// The data contract of the Polycube filters: the name of every array they read or write, one
// definition each (Documentation/UserGuide.md describes them). Point, cell and field data as
// noted; field arrays hold one value unless noted.
//
// The hand-off from the deformation to the hex extraction is part of it: the tetrahedra carry
// their polycube coordinates (point array PolycubeCoordinates) and the labeled boundary they
// were built on (field arrays BoundaryTriangles and BoundaryLabels; the tet mesh's points
// 0..n-1 are the boundary's vertices), so that the hex extraction needs that one dataset.
#pragma once

namespace polycube
{
namespace names
{
// Labels and charts.
constexpr const char* PolycubeLabel = "PolycubeLabel"; ///< cell: 0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z
constexpr const char* ChartId = "ChartId";             ///< cell: chart of each triangle, 0..n-1
constexpr const char* NumberOfCharts = "NumberOfCharts";
constexpr const char* Genus = "Genus";

// Initial labeling (field).
constexpr const char* LabelingDataEnergy = "LabelingDataEnergy";
constexpr const char* LabelingSmoothnessEnergy = "LabelingSmoothnessEnergy";
constexpr const char* LabelingEnergy = "LabelingEnergy";
constexpr const char* LabelingSweeps = "LabelingSweeps";
/// The graph-cut weights the labeling used; the optimiser's local cuts use the same.
constexpr const char* LabelingFidelity = "LabelingFidelity";
constexpr const char* LabelingCompactness = "LabelingCompactness";

// Corner classification: point arrays of the surface and of the corners output.
constexpr const char* CornerType = "CornerType"; ///< 0 none, 3/5/6 V3/V5/V6, k>=7 V_k, -1 error
constexpr const char* CornerConnectivity = "CornerConnectivity";
constexpr const char* TurningPoint = "TurningPoint";
// Boundary loops output, cell arrays.
constexpr const char* LoopDelta = "LoopDelta"; ///< +1 outer loop, -1 inner
constexpr const char* T1 = "T1";
constexpr const char* T2 = "T2";
constexpr const char* T3 = "T3";
constexpr const char* T4 = "T4";
constexpr const char* LoopResidual = "LoopResidual"; ///< n(T1) - n(T3) - 2 n(T4) - 4 delta
// Validity (field).
constexpr const char* NumberOfLoops = "NumberOfLoops";
constexpr const char* NumberOfCorners = "NumberOfCorners";
constexpr const char* nV3 = "nV3";
constexpr const char* nV5 = "nV5";
constexpr const char* nV6 = "nV6";
constexpr const char* nV6Connectivity3 = "nV6Connectivity3";
constexpr const char* nV6Connectivity4 = "nV6Connectivity4";
constexpr const char* nV6Connectivity6 = "nV6Connectivity6";
constexpr const char* nErrorVertices = "nErrorVertices";
constexpr const char* nTurningPoints = "nTurningPoints";
constexpr const char* Condition1 = "Condition1";
constexpr const char* Condition2 = "Condition2";
constexpr const char* Condition3 = "Condition3";
constexpr const char* EnhancedValid = "EnhancedValid";
constexpr const char* TraditionalValid = "TraditionalValid";
constexpr const char* InvalidityScore = "InvalidityScore";
constexpr const char* ValidityEnergy = "ValidityEnergy";
constexpr const char* ValidityFailures = "ValidityFailures"; ///< string array, one sentence each

// Label optimiser (field).
constexpr const char* OptimizerFitness = "OptimizerFitness";
constexpr const char* OptimizerDistortion = "OptimizerDistortion";
constexpr const char* OptimizerStartDistortion = "OptimizerStartDistortion";
/// One tuple per I-GA operator (children, kept, validity drops, best validity drops) and the
/// operators' names, in the same order.
constexpr const char* OptimizerOperators = "OptimizerOperators";
constexpr const char* OptimizerOperatorNames = "OptimizerOperatorNames";
constexpr const char* OptimizerFidelity = "OptimizerFidelity";
constexpr const char* OptimizerCompactness = "OptimizerCompactness";
constexpr const char* OptimizerGenerations = "OptimizerGenerations";
constexpr const char* OptimizerRestarts = "OptimizerRestarts";
constexpr const char* OptimizerEvaluations = "OptimizerEvaluations";
constexpr const char* OptimizerChangedTriangles = "OptimizerChangedTriangles";
constexpr const char* OptimizerTurningBoundaries = "OptimizerTurningBoundaries";
constexpr const char* OptimizerRepairedTriangles = "OptimizerRepairedTriangles";
constexpr const char* OptimizerFacingAwayRepairs = "OptimizerFacingAwayRepairs";
constexpr const char* OptimizerOverlapSteps = "OptimizerOverlapSteps";
constexpr const char* OptimizerOverlappingCharts = "OptimizerOverlappingCharts";
constexpr const char* OptimizerSeconds = "OptimizerSeconds";
constexpr const char* OptimizerValid = "OptimizerValid";
constexpr const char* OptimizerProxyTriangles = "OptimizerProxyTriangles";
constexpr const char* OptimizerProxyGenerations = "OptimizerProxyGenerations";
// Its run table (one row per generation), columns.
constexpr const char* Generation = "Generation";
constexpr const char* BestFitness = "BestFitness";
constexpr const char* Distortion = "Distortion";
constexpr const char* Fidelity = "Fidelity";
constexpr const char* Compactness = "Compactness";
constexpr const char* Charts = "Charts";
constexpr const char* Seconds = "Seconds";

// Surface remeshing (field).
constexpr const char* RemeshTargetEdgeLength = "RemeshTargetEdgeLength";
constexpr const char* RemeshMinimumAngle = "RemeshMinimumAngle";
constexpr const char* RemeshFeatureEdges = "RemeshFeatureEdges";
constexpr const char* RemeshCornerVertices = "RemeshCornerVertices";
constexpr const char* RemeshMaximumDistance = "RemeshMaximumDistance";

// Deformation: the tetrahedra.
constexpr const char* PolycubeCoordinates = "PolycubeCoordinates"; ///< point, 3 components
constexpr const char* VolumeRatio = "VolumeRatio";                 ///< cell: det J
constexpr const char* Stretch = "Stretch";                         ///< cell: sigma_max / sigma_min
constexpr const char* ConformalDistortion = "ConformalDistortion"; ///< cell
constexpr const char* BoundaryTriangles = "BoundaryTriangles"; ///< field, 3 point ids per boundary triangle
constexpr const char* BoundaryLabels = "BoundaryLabels";       ///< field, one label per boundary triangle
constexpr const char* NumberOfTets = "NumberOfTets";
constexpr const char* InvertedTets = "InvertedTets";
constexpr const char* FlippedBoundaryTriangles = "FlippedBoundaryTriangles";
constexpr const char* PlanarityError = "PlanarityError";
constexpr const char* MinVolumeRatio = "MinVolumeRatio";
constexpr const char* MaxVolumeRatio = "MaxVolumeRatio";
constexpr const char* MeanStretch = "MeanStretch";
constexpr const char* MaxStretch = "MaxStretch";
constexpr const char* MeanConformalDistortion = "MeanConformalDistortion";
constexpr const char* MaxConformalDistortion = "MaxConformalDistortion";
constexpr const char* DeformationSeconds = "DeformationSeconds";
constexpr const char* MapValid = "MapValid";
constexpr const char* RelabeledTriangles = "RelabeledTriangles";
constexpr const char* InsertedSurfacePoints = "InsertedSurfacePoints";
constexpr const char* StraightenedEdges = "StraightenedEdges";
constexpr const char* CornerSplits = "CornerSplits";
constexpr const char* TetrahedralizationSeconds = "TetrahedralizationSeconds";
constexpr const char* ArapSeconds = "ArapSeconds";
constexpr const char* UntangleSeconds = "UntangleSeconds";
constexpr const char* ArapIterations = "ArapIterations";
constexpr const char* LbfgsIterations = "LbfgsIterations";
// Deformation: the polycube surface.
constexpr const char* OriginalCoordinates = "OriginalCoordinates"; ///< point, 3 components
constexpr const char* ChartPlane = "ChartPlane";                   ///< field, one value per chart

// Hex extraction.
constexpr const char* ScaledJacobian = "ScaledJacobian";                   ///< cell (Verdict)
constexpr const char* EdgeRatio = "EdgeRatio"; ///< cell (Verdict: longest over shortest edge)
constexpr const char* MaxEdgeRatio = "MaxEdgeRatio";
constexpr const char* NeedleHexes = "NeedleHexes"; ///< hexes whose edge ratio is above NeedleEdgeRatio
constexpr double NeedleEdgeRatio = 100.0;
constexpr const char* SurfaceDeviation = "SurfaceDeviation";               ///< cell
constexpr const char* PolycubeGridCoordinates = "PolycubeGridCoordinates"; ///< point, 3 components
constexpr const char* NumberOfHexes = "NumberOfHexes";
constexpr const char* MinScaledJacobian = "MinScaledJacobian";
constexpr const char* MeanScaledJacobian = "MeanScaledJacobian";
constexpr const char* MaxScaledJacobian = "MaxScaledJacobian";
constexpr const char* InvertedHexes = "InvertedHexes";
constexpr const char* HausdorffDistance = "HausdorffDistance";
constexpr const char* RelativeHausdorffDistance = "RelativeHausdorffDistance";
constexpr const char* HausdorffUncertainty = "HausdorffUncertainty";
constexpr const char* RelativeHausdorffUncertainty = "RelativeHausdorffUncertainty";
constexpr const char* HausdorffCertified = "HausdorffCertified";
constexpr const char* HausdorffPoint = "HausdorffPoint"; ///< field, 3 components
constexpr const char* HexScale = "HexScale";
constexpr const char* GridExtents = "GridExtents"; ///< field, 3 values
constexpr const char* Padded = "Padded";
constexpr const char* PaddingHexes = "PaddingHexes";
constexpr const char* PaddedSelectively = "PaddedSelectively";
constexpr const char* PaddingThickness = "PaddingThickness"; ///< field: the kept layer's, 0 when not padded
constexpr const char* PaddedCharts = "PaddedCharts"; ///< field, 2 values: charts padded, charts
constexpr const char* CollapsedLayers = "CollapsedLayers";
constexpr const char* SmoothingSweeps = "SmoothingSweeps";
constexpr const char* FittingSweeps = "FittingSweeps";
constexpr const char* FittedMoves = "FittedMoves";
constexpr const char* FinalFittedMoves = "FinalFittedMoves";
constexpr const char* OptimizationSweeps = "OptimizationSweeps";
constexpr const char* OptimizedMoves = "OptimizedMoves";
constexpr const char* InversionRepairSweeps = "InversionRepairSweeps";
constexpr const char* CornerPassMoves = "CornerPassMoves";
constexpr const char* MovedCorners = "MovedCorners";
constexpr const char* ExtractionSeconds = "ExtractionSeconds";
/// 1 when the mesh meets the quality gates (MaximumInvertedHexes, MaximumRelativeHausdorff).
constexpr const char* QualityGatesPassed = "QualityGatesPassed";
constexpr const char* QualityGateFailures = "QualityGateFailures"; ///< string array, one sentence each
/// Field data of the whole-pipeline outputs (vtkPolycubeMesher, `polycube run`): the frame the
/// polycube's axes take. 9 values, row-major: row i is the polycube's axis i (label 2i is its +
/// side) in the input's coordinates; the identity when the input's own axes were kept.
constexpr const char* PolycubeAxes = "PolycubeAxes";
/// The angle between the input's axes and PolycubeAxes, in degrees (0 when kept).
constexpr const char* AxesTurnedDegrees = "AxesTurnedDegrees";
} // namespace names
} // namespace polycube
