// LabelOptimizer: the immune genetic algorithm (I-GA, He et al. IMR 2024, Algorithm 1) that
// turns a starting labeling (the graph cut) into one that is valid by the validity theorem.
//
// fitness(l) = w1 Ev(l) + w2 Ew(l) + w3 Ef(l) + w4 Ec(l)
//   Ev: ValidityReport::validityEnergy (0 exactly when valid), or Evocube's invalidity score in
//       the traditional mode; plus, with requireRealisable, the RealisabilityChecker defects;
//   Ew: distortion of the fast surface polycube (SurfacePolycubeMap). It costs a least-squares
//       solve per labeling (3-20 ms, against 0.2-1.5 ms for the rest) and cannot change the
//       order between labelings of different Ev (w1 dominates). With `distortionInSearch`, the
//       valid children that can enter the population get it (the paper's fitness), computed on
//       a coarse remeshing of the surface (`distortionProxyTriangles`); by default the search
//       ranks by the other three terms (Ew counts as 0 there and in the history). Either way an
//       archive keeps the `archiveSize` best distinct valid labelings, they get their exact Ew at
//       the end, and the archived labeling of best full fitness is returned;
//   Ef: fidelity, area-weighted mean of 1 - n_t . d_l;
//   Ec: compactness, total chart boundary length / sqrt(surface area).
//
// Each generation makes `offspringCount` children from the population: a child is a mutant of
// one rank-biased parent (mutations aimed at the defects the ValidityReport names: error
// vertices, corners of loops with a nonzero residual, charts with too few neighbours, turning
// points, opposite-label boundaries in the traditional mode; random boundary moves otherwise)
// or, with `crossoverProbability`, a chart-by-chart crossover of two parents; then small new
// islands are absorbed. The immune sort ranks parents and children by fitness and moves an
// individual within `similarityThreshold` (Hamming distance, fraction of triangles) of a better
// one behind all others, so the kept `populationSize` stay diverse. The best distinct valid
// labelings are archived. Every child's random stream is derived from (seed, generation, child index) and
// children are evaluated independently, so results are identical for any thread count.
#pragma once

#include "ChartOverlapRepair.h"
#include "TriangleMesh.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace polycube
{

class LabelOptimizer
{
public:
  enum class ValidityMode
  {
    Enhanced = 0,    // the validity theorem (Ev of eq. 4.11, enhancedValid)
    Traditional = 1, // PolyCut/Evocube: invalidity score, traditionalValid
  };

  struct Options
  {
    /// M: individuals kept between generations.
    int populationSize = 16;
    /// N: children made per generation.
    int offspringCount = 24;
    /// t: upper bound on generations.
    int maximumGenerations = 300;
    /// Once a valid labeling is found: stop when the best fitness has not improved by more
    /// than `improvementTolerance` (relative) for this many generations. The fitness read here
    /// leaves Ew out (with distortionInSearch, Ew keeps falling by small steps long after the
    /// other terms have settled).
    int stallGenerations = 15;
    double improvementTolerance = 1e-3;
    /// Before: stop when the smallest validity term has not decreased for this many generations.
    int invalidStallGenerations = 80;
    /// When the search for validity stalls, it starts again this many times from the best
    /// labeling found, with a new population, each restart stopping after
    /// `restartStallGenerations` generations without a smaller validity term.
    int restarts = 3;
    int restartStallGenerations = 40;
    /// While searching for validity, every `escalationGenerations` generations without a smaller
    /// validity term raise the escalation level by one (at most `maximumEscalation`): mutation
    /// radii grow by the factor 1 + level and children get up to `level` more mutations, so the
    /// search can leave a local minimum that small moves cannot (0 switches it off).
    int escalationGenerations = 10;
    int maximumEscalation = 3;
    /// w1 (per unit of Ev or invalidity score), w2 (Ew), w3 (Ef), w4 (Ec).
    double validityWeight = 1000.0;
    double distortionWeight = 1.0;
    double fidelityWeight = 10.0;
    double compactnessWeight = 0.05;
    /// Whether Ew counts while the population evolves (the paper's fitness): every valid
    /// child that can enter the population gets its surface polycube map. Off: Ew only
    /// chooses among the archived valid labelings at the end. Off by default: on the bundled
    /// models it lowers Ew at 0.9-1.5x the search time, but the hex meshes come out better in
    /// as many runs as worse (Documentation/results.md, "Distortion during the search").
    bool distortionInSearch = false;
    /// With distortionInSearch: while the population evolves, Ew is that of a coarse remeshing
    /// of the surface of about this many triangles, each taking the label of the surface
    /// triangle closest to its centroid; the archived labelings get the exact Ew before the
    /// final choice. Used when the surface has more than twice as many triangles; 0: exact
    /// throughout. At 2,000 triangles spot's search went astray (its Ew rose); at 5,000 the Ew
    /// returned on fandisk and rocker-arm is within 6 % of that of a search with the exact Ew.
    int distortionProxyTriangles = 5000;
    /// Each mutant gets 1..maximumMutations mutations.
    int maximumMutations = 2;
    /// Largest region radius of a mutation, in triangle rings.
    int maximumMutationRadius = 8;
    /// Probability that a mutation re-solves a band around its target by a local graph cut
    /// (LocalGraphCut: the start labeling's energy with the target's label forced, forbidden or
    /// only smoothed, or a chart's label forbidden to dissolve it) instead of relabeling a
    /// region by normal thresholds.
    double graphCutProbability = 0.5;
    /// Fidelity and compactness weights of the labeling energy (LabelingEnergy.h) that the
    /// local graph cut re-solves bands with. Give those the start labeling was made with (the
    /// defaults are InitialLabeling's), so that a re-solved band keeps the start's balance
    /// between following the normals and short chart boundaries.
    double labelingFidelity = 3.0;
    double labelingCompactness = 1.0;
    /// Probability that a mutation of a valid parent gives a random region where the labeling
    /// differs from the start back its start labels (undoing changes validity does not need;
    /// before validity such moves pull the search back into the start's local minimum).
    double revertProbability = 0.3;
    /// Probability that a child is a crossover of two parents instead of a mutant.
    double crossoverProbability = 0.2;
    /// Hamming distance (fraction of triangles) under which an individual counts as a copy of
    /// a better one in the immune sort.
    double similarityThreshold = 0.001;
    /// After a mutation, charts touching the changed triangles with fewer triangles than this
    /// are absorbed into their neighbours (0 switches the clean-up off).
    int minimumIslandSize = 4;
    /// Valid labelings kept for the final choice by the full fitness (with Ew).
    int archiveSize = 8;
    /// Seed of all random choices.
    std::uint64_t seed = 1;
    /// Worker threads for the children (0: std::thread::hardware_concurrency()).
    int numberOfThreads = 0;
    ValidityMode validityMode = ValidityMode::Enhanced;
    /// ValidityChecker's general-valence option (V_k for k >= 7).
    bool generalValence = false;
    /// Also require what PolycubeDeformation::Map needs beyond the theorem (RealisabilityChecker:
    /// all six labels, no opposite labels across an edge, every chart bordering both other axes,
    /// no triangle flattened onto a plane of another axis). Each defect then counts like one unit
    /// of the validity term and "valid" means valid and realisable; children get their flattened
    /// triangles relabeled to the plane they lie on. Off: the theorem alone decides (its expanded
    /// solvable space allows opposite labels side by side, which the map cannot realise yet).
    bool requireRealisable = true;
    /// With requireRealisable: afterwards, relabel next to polycube edges that turn back along
    /// their axis (TurningBoundaryRepair), keeping the labeling valid and realisable.
    bool repairTurningBoundaries = true;
    /// With requireRealisable: then relabel clusters of triangles whose label faces away from
    /// their normal (FacingAwayRepair), keeping the labeling valid and realisable.
    bool repairFacingAway = true;
    /// With requireRealisable: then give steps to the charts that overlap themselves along their
    /// axis by at least chartOverlapGapFraction of the bounding-box diagonal (ChartOverlapRepair:
    /// the top of a helical ramp, which the map would flatten onto itself), keeping the labeling
    /// valid and realisable. Off by default; the pipeline's retries turn it on where a labeling
    /// with such charts failed.
    bool repairChartOverlaps = false;
    double chartOverlapGapFraction = 0.02;
    /// Probability that a move aimed at a corner or vertex of a loop with a nonzero residual
    /// re-solves a band around it by a local graph cut offered every label but the opposite of
    /// the loop's chart's (Operator::EveryLabelCut), the only move that can add charts of labels
    /// absent around the defect. 0: such moves only at shape defects. Measured at 0.15 on
    /// cheburashka seeds 1-5 and rocker-arm, spot, fandisk seeds 1-3 (Documentation/results.md,
    /// "What each operator of the I-GA does"): 12 of 14 valid against 13 of 14, so it stays off.
    double everyLabelCutProbability = 0.0;
    /// Probability that a mutation of a valid parent merges the two V5 corners of a short
    /// polycube edge into one 4-connected V6 (Operator::MergeCorners): the edge between charts
    /// A and B shrinks to a vertex where the third charts of its two ends (opposite labels C and
    /// -C) meet, which keeps the Gauss-Bonnet count (two V5 count as one V6) and, where A and B
    /// each had one convex and one concave corner there, every loop's. The only move that
    /// builds a V6. Only edges of at most `maximumMergeEdgeLength` mesh edges: a longer one is
    /// mostly a wall between a floor and a ceiling (fandisk), not a split saddle. Off (0) by
    /// default: on the bundled models and the field corpus 3 of 1,139 merged children survived
    /// and no result gained a V6 (Documentation/results.md, "What each operator of the I-GA does").
    double cornerMergeProbability = 0.0;
    int maximumMergeEdgeLength = 4;
    /// A surface of more than 1.5 times this many triangles is optimised on a proxy: the
    /// surface remeshed (feature-preserving) to about this many triangles. The start labeling
    /// is carried to the proxy, the search runs there, and its result is carried back
    /// (LabelTransfer.h) and checked on the surface itself; only when it is not valid there
    /// does a search run on the surface, from it. So the search's cost and its result follow
    /// the shape, not the tessellation. 0: always search on the surface itself.
    int proxyTriangles = 20000;
    /// Seeds tried on the proxy (seed, seed + 1, ...) until one gives a valid labeling there.
    int proxySeeds = 3;
    /// When the labeling carried back from a valid proxy labeling is not valid on the surface,
    /// it is first repaired within `proxyRepairRings` vertex rings of its defects
    /// (changeableTriangles; then twice and four times as many), which keeps the proxy's
    /// charts. When that finds no valid labeling: on, a short search over the whole surface
    /// from it; off (for a caller that builds the map on the proxy, whose charts the surface's
    /// labeling must keep), it is returned as it is.
    bool searchSurfaceAfterProxy = true;
    int proxyRepairRings = 3;
    /// Per triangle: 1 where the search may change the label; empty: everywhere. Elsewhere
    /// every child keeps the start labeling's label, and the turning-boundary and facing-away
    /// repairs of the result are skipped.
    std::vector<char> changeableTriangles;
    /// Where the labeling must keep the shape (the pipeline's retries set this where a mesh was
    /// too far from its surface): a triangle whose centroid lies within `shapeRegionRadius` of
    /// one of `shapeRegionPoints` needs a label direction d with n . d >=
    /// `shapeRegionMinimumAlignment` (default 0: it does not face away from its label). Each
    /// triangle there that has not counts like one unit of the validity term (Fitness::
    /// shapeDefects), so "valid" includes it and the mutations aim at it. Empty: no region.
    std::vector<Vec3> shapeRegionPoints;
    double shapeRegionRadius = 0.0;
    double shapeRegionMinimumAlignment = 0.0;
  };

  /// The terms of one labeling's fitness.
  struct Fitness
  {
    double total = 0.0;
    /// Ev (enhanced mode) or the invalidity score (traditional mode): the term weighted by w1.
    int validityTerm = 0;
    /// ValidityReport::validityEnergy and invalidityScore, whatever the mode.
    int validityEnergy = 0;
    int invalidityScore = 0;
    double distortion = 0.0;
    /// Whether `distortion` was computed (else it counts as 0, see the comment on Ew above),
    /// and whether on the coarse remeshing (Options::distortionProxyTriangles).
    bool hasDistortion = false;
    bool coarseDistortion = false;
    double fidelity = 0.0;
    double compactness = 0.0;
    int charts = 0;
    /// RealisabilityChecker counts (computed whatever requireRealisable says) and their sum.
    int missingLabels = 0;
    int oppositeEdges = 0;
    int chartsMissingAxis = 0;
    int flattenedTriangles = 0;
    int realisabilityDefects = 0;
    /// Triangles of the shape region (Options::shapeRegionPoints) whose label departs too far
    /// from their normal; part of validityTerm.
    int shapeDefects = 0;
    /// Valid under the selected mode (and realisable when requireRealisable is on).
    bool valid = false;
  };

  /// The kinds of variation a child can come from (a child of several mutations counts for each
  /// kind it used once).
  enum class Operator
  {
    Crossover = 0,   // a random half of the first parent's charts take the second's labels
    Revert,          // a patch that differs from the start gets its start labels back
    Straighten,      // a small fan at a turning point relabeled
    DissolveFlood,   // a chart named by a defect dissolved by a flood from its boundary
    DissolveCut,     // ... or by a local graph cut that forbids its label
    DefectCut,       // a band around a defect's vertex re-solved by a local graph cut
    DefectRelabel,   // a region around a defect's vertex relabeled by normal thresholds
    BoundaryCut,     // the same two at a random chart-boundary vertex
    BoundaryRelabel,
    EveryLabelCut,   // a band around a shape defect (or, with everyLabelCutProbability, a loop
                     // defect) re-solved by a local graph cut offered every label but the opposite
                     // of the defect chart's: new charts where no neighbour has their label
    MergeCorners,    // the two V5 ends of a short polycube edge merged into one 4-connected V6
    Count
  };
  static const char* OperatorName(Operator op);

  /// What one kind of variation did over a run: children made with it, those kept in the
  /// population by the immune sort, those with a smaller validity term than their parent and
  /// those that lowered the population's best validity term.
  struct OperatorRecord
  {
    long long children = 0;
    long long survived = 0;
    long long validityDrops = 0;
    long long bestValidityDrops = 0;
  };

  /// One row of the run history.
  struct GenerationRecord
  {
    int generation = 0;
    /// The best individual of the population after this generation.
    Fitness best;
    /// Evaluations so far, and wall-clock seconds since Run() began.
    long long evaluations = 0;
    double seconds = 0.0;
    /// Per Operator: what the children of this generation did (Result::operators sums these
    /// over the run's generations).
    std::vector<OperatorRecord> operators;
  };

  struct Result
  {
    /// The best valid labeling found (by the full fitness, among the archive), else the best
    /// labeling of the last population.
    std::vector<int> labels;
    Fitness fitness;
    bool valid = false;
    /// Triangles whose label differs from the starting labeling.
    int changedTriangles = 0;
    /// The starting labeling's fitness.
    Fitness startFitness;
    /// Ew of the starting labeling, valid or not (startFitness has it only when valid).
    double startDistortion = 0.0;
    std::vector<GenerationRecord> history;
    long long evaluations = 0;
    int generations = 0;
    /// Restarts from the best labeling after the search for validity stalled.
    int restarts = 0;
    /// Per Operator (indexed by its value): what each kind of variation did. Summed over every
    /// search of the run (the proxy's and the surface's).
    std::vector<OperatorRecord> operators = std::vector<OperatorRecord>(static_cast<int>(Operator::Count));
    double seconds = 0.0;
    /// The progress callback asked to stop.
    bool aborted = false;
    /// TurningBoundaryRepair: turning polycube edges before / after; triangles relabeled by it
    /// and FacingAwayRepair.
    int turningBoundariesBefore = 0, turningBoundariesAfter = 0;
    int repairedTriangles = 0;
    /// FacingAwayRepair: clusters relabeled.
    int facingAwayClustersRepaired = 0;
    /// ChartOverlapRepair (Options::repairChartOverlaps): what it found and did.
    ChartOverlapRepairResult chartOverlapRepair;
    /// The proxy's triangles when the search ran on one (0: on the surface itself), whether
    /// proxyLabels is valid on the proxy, the generations on the proxy (the rest of
    /// `generations` ran on the surface), and the seconds the proxy took to build. When
    /// remeshing failed, `proxyMessage` says why and the search ran on the surface.
    int proxyTriangles = 0;
    bool proxyValid = false;
    int proxyGenerations = 0;
    double proxySeconds = 0.0;
    std::string proxyMessage;
    /// The proxy and its labeling (empty when the search ran on the surface itself); when the
    /// proxy's search found no valid labeling but the surface's did, proxyLabels is that one
    /// carried back to the proxy, and proxyValid says whether it is valid there.
    TriangleMesh proxy;
    std::vector<int> proxyLabels;
  };

  /// Called after every generation with the fraction of maximumGenerations done; return false
  /// to stop (the best labeling so far is returned).
  using ProgressCallback = std::function<bool(double)>;

  LabelOptimizer() = default;
  explicit LabelOptimizer(const Options& options) : options(options) {}

  void SetOptions(const Options& opts) { this->options = opts; }
  const Options& GetOptions() const { return this->options; }
  void SetProgressCallback(ProgressCallback callback) { this->progress = std::move(callback); }

  /// Optimises from `start` (one label 0..5 per triangle). The mesh must be closed, manifold,
  /// connected and outward oriented with its adjacency built (MeshValidator::CheckAndOrient).
  /// Searches on a proxy when the surface is large (see proxyTriangles).
  Result Run(const TriangleMesh& mesh, const std::vector<int>& start) const;

  /// The fitness of one labeling under the options (Ew computed when it is valid and w2 > 0).
  Fitness Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels) const;

  /// Ew of any labeling, valid or not (the cap when the surface polycube cannot be solved).
  static double Distortion(const TriangleMesh& mesh, const std::vector<int>& labels);

private:
  /// The search on the surface itself.
  Result Search(const TriangleMesh& mesh, const std::vector<int>& start) const;
  /// The search on a proxy of the surface, its result carried back (see proxyTriangles).
  Result SearchOnProxy(const TriangleMesh& mesh, const std::vector<int>& start) const;
  /// SearchOnProxy's search on the proxy: the seeds one after the other until one is valid.
  Result SearchSeedsOnProxy(const TriangleMesh& proxy, const std::vector<int>& proxyStart, bool& aborted) const;
  /// SearchOnProxy's repair of a labeling carried back to the surface when the map is built on
  /// the proxy: the short search bound to the triangles near its defects; true when `repaired`
  /// is valid.
  bool RepairNearDefects(
    const TriangleMesh& mesh, const std::vector<int>& carried, Result& repaired, bool& aborted) const;

  Options options;
  ProgressCallback progress;
};

} // namespace polycube
