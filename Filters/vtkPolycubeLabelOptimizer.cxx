#include "vtkPolycubeLabelOptimizer.h"

#include "PolycubeArrayNames.h"

#include "LabelOptimizer.h"
#include "ValidityChecker.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <algorithm>

#include <exception>

vtkStandardNewMacro(vtkPolycubeLabelOptimizer);

using A = vtkPolycubeSurfaceAdapter;

vtkPolycubeLabelOptimizer::vtkPolycubeLabelOptimizer()
{
  this->SetNumberOfOutputPorts(2);
}

vtkTable* vtkPolycubeLabelOptimizer::GetRunTableOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkPolycubeLabelOptimizer::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkPolycubeLabelOptimizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    table->Initialize();
    return 0;
  };
  try
  {
    polycube::TriangleMesh mesh;
    polycube::ValidationReport validation;
    std::vector<int> start;
    std::string error;
    Eigen::Matrix3d axes; // the labels' frame; the output keeps the input's points
    if (!vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(
          input, this->LabelArrayName.c_str(), mesh, validation, start, error, &axes))
    {
      return fail(error);
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, validation);

    // The local graph cuts use the weights the input's labeling used, when it says.
    polycube::LabelOptimizer::Options options = this->Options;
    vtkFieldData* inputFields = input->GetFieldData();
    if (vtkDataArray* fidelity = inputFields->GetArray(polycube::names::LabelingFidelity))
    {
      options.labelingFidelity = fidelity->GetTuple1(0);
    }
    if (vtkDataArray* compactness = inputFields->GetArray(polycube::names::LabelingCompactness))
    {
      options.labelingCompactness = compactness->GetTuple1(0);
    }
    polycube::LabelOptimizer optimizer(options);
    optimizer.SetProgressCallback([this](double progress) {
      this->UpdateProgress(progress);
      return !this->GetAbortExecute();
    });
    const polycube::LabelOptimizer::Result result = optimizer.Run(mesh, start);
    if (result.aborted)
    {
      return fail("label optimisation aborted");
    }

    polycube::ValidityChecker::Options checkerOptions;
    checkerOptions.generalValence = this->Options.generalValence;
    polycube_vtk::WriteOptimization(input, this->LabelArrayName.c_str(), mesh,
      validation.flippedInward || validation.reorientedConsistently, result,
      polycube::ValidityChecker(checkerOptions).Evaluate(mesh, result.labels), output, table);
    if (!result.valid)
    {
      vtkWarningMacro(<< "no labeling valid by the "
                      << (this->GetValidityMode() == TRADITIONAL ? "traditional criterion" : "validity theorem")
                      << " found in " << result.generations << " generations (best validity energy "
                      << result.fitness.validityEnergy << "): try another Seed or more generations");
    }
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("label optimisation failed: ") + e.what());
  }
}

void vtkPolycubeLabelOptimizer::SetPopulationSize(int value)
{
  A::SetOption(this, this->Options.populationSize, A::Clamp<int>(value, 2, 10000));
}

void vtkPolycubeLabelOptimizer::SetOffspringCount(int value)
{
  A::SetOption(this, this->Options.offspringCount, A::Clamp<int>(value, 1, 10000));
}

void vtkPolycubeLabelOptimizer::SetMaximumGenerations(int value)
{
  A::SetOption(this, this->Options.maximumGenerations, A::Clamp<int>(value, 0, 1000000));
}

void vtkPolycubeLabelOptimizer::SetStallGenerations(int value)
{
  A::SetOption(this, this->Options.stallGenerations, A::Clamp<int>(value, 1, 1000000));
}

void vtkPolycubeLabelOptimizer::SetInvalidStallGenerations(int value)
{
  A::SetOption(this, this->Options.invalidStallGenerations, A::Clamp<int>(value, 1, 1000000));
}

void vtkPolycubeLabelOptimizer::SetRestarts(int value)
{
  A::SetOption(this, this->Options.restarts, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeLabelOptimizer::SetRestartStallGenerations(int value)
{
  A::SetOption(this, this->Options.restartStallGenerations, A::Clamp<int>(value, 1, 1000000));
}

void vtkPolycubeLabelOptimizer::SetValidityWeight(double value)
{
  A::SetOption(this, this->Options.validityWeight, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeLabelOptimizer::SetDistortionWeight(double value)
{
  A::SetOption(this, this->Options.distortionWeight, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeLabelOptimizer::SetFidelityWeight(double value)
{
  A::SetOption(this, this->Options.fidelityWeight, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeLabelOptimizer::SetCompactnessWeight(double value)
{
  A::SetOption(this, this->Options.compactnessWeight, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeLabelOptimizer::SetMaximumMutations(int value)
{
  A::SetOption(this, this->Options.maximumMutations, A::Clamp<int>(value, 1, 1000));
}

void vtkPolycubeLabelOptimizer::SetMaximumMutationRadius(int value)
{
  A::SetOption(this, this->Options.maximumMutationRadius, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeLabelOptimizer::SetCrossoverProbability(double value)
{
  A::SetOption(this, this->Options.crossoverProbability, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeLabelOptimizer::SetCornerMergeProbability(double value)
{
  A::SetOption(this, this->Options.cornerMergeProbability, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeLabelOptimizer::SetNumberOfThreads(int value)
{
  A::SetOption(this, this->Options.numberOfThreads, A::Clamp<int>(value, 0, 256));
}

void vtkPolycubeLabelOptimizer::SetDistortionInSearch(bool value)
{
  A::SetOption(this, this->Options.distortionInSearch, value);
}

void vtkPolycubeLabelOptimizer::SetRequireRealisable(bool value)
{
  A::SetOption(this, this->Options.requireRealisable, value);
}

void vtkPolycubeLabelOptimizer::SetGeneralValence(bool value)
{
  A::SetOption(this, this->Options.generalValence, value);
}

void vtkPolycubeLabelOptimizer::SetRepairTurningBoundaries(bool value)
{
  A::SetOption(this, this->Options.repairTurningBoundaries, value);
}

void vtkPolycubeLabelOptimizer::SetRepairFacingAway(bool value)
{
  A::SetOption(this, this->Options.repairFacingAway, value);
}

void vtkPolycubeLabelOptimizer::SetRepairChartOverlaps(bool value)
{
  A::SetOption(this, this->Options.repairChartOverlaps, value);
}

void vtkPolycubeLabelOptimizer::SetProxyTriangles(int value)
{
  A::SetOption(this, this->Options.proxyTriangles, std::max(0, value));
}

int vtkPolycubeLabelOptimizer::GetProxyTriangles()
{
  return this->Options.proxyTriangles;
}

int vtkPolycubeLabelOptimizer::GetPopulationSize()
{
  return this->Options.populationSize;
}

int vtkPolycubeLabelOptimizer::GetOffspringCount()
{
  return this->Options.offspringCount;
}

int vtkPolycubeLabelOptimizer::GetMaximumGenerations()
{
  return this->Options.maximumGenerations;
}

int vtkPolycubeLabelOptimizer::GetStallGenerations()
{
  return this->Options.stallGenerations;
}

int vtkPolycubeLabelOptimizer::GetInvalidStallGenerations()
{
  return this->Options.invalidStallGenerations;
}

int vtkPolycubeLabelOptimizer::GetRestarts()
{
  return this->Options.restarts;
}

int vtkPolycubeLabelOptimizer::GetRestartStallGenerations()
{
  return this->Options.restartStallGenerations;
}

double vtkPolycubeLabelOptimizer::GetValidityWeight()
{
  return this->Options.validityWeight;
}

double vtkPolycubeLabelOptimizer::GetDistortionWeight()
{
  return this->Options.distortionWeight;
}

double vtkPolycubeLabelOptimizer::GetFidelityWeight()
{
  return this->Options.fidelityWeight;
}

double vtkPolycubeLabelOptimizer::GetCompactnessWeight()
{
  return this->Options.compactnessWeight;
}

int vtkPolycubeLabelOptimizer::GetMaximumMutations()
{
  return this->Options.maximumMutations;
}

int vtkPolycubeLabelOptimizer::GetMaximumMutationRadius()
{
  return this->Options.maximumMutationRadius;
}

double vtkPolycubeLabelOptimizer::GetCornerMergeProbability()
{
  return this->Options.cornerMergeProbability;
}

double vtkPolycubeLabelOptimizer::GetCrossoverProbability()
{
  return this->Options.crossoverProbability;
}

int vtkPolycubeLabelOptimizer::GetNumberOfThreads()
{
  return this->Options.numberOfThreads;
}

bool vtkPolycubeLabelOptimizer::GetDistortionInSearch()
{
  return this->Options.distortionInSearch;
}

bool vtkPolycubeLabelOptimizer::GetRequireRealisable()
{
  return this->Options.requireRealisable;
}

bool vtkPolycubeLabelOptimizer::GetGeneralValence()
{
  return this->Options.generalValence;
}

bool vtkPolycubeLabelOptimizer::GetRepairTurningBoundaries()
{
  return this->Options.repairTurningBoundaries;
}

bool vtkPolycubeLabelOptimizer::GetRepairFacingAway()
{
  return this->Options.repairFacingAway;
}

bool vtkPolycubeLabelOptimizer::GetRepairChartOverlaps()
{
  return this->Options.repairChartOverlaps;
}

void vtkPolycubeLabelOptimizer::SetValidityMode(int mode)
{
  A::SetOption(this, this->Options.validityMode,
    A::Clamp(mode, static_cast<int>(ENHANCED), static_cast<int>(TRADITIONAL)) == TRADITIONAL
      ? polycube::LabelOptimizer::ValidityMode::Traditional
      : polycube::LabelOptimizer::ValidityMode::Enhanced);
}

int vtkPolycubeLabelOptimizer::GetValidityMode()
{
  return this->Options.validityMode == polycube::LabelOptimizer::ValidityMode::Traditional ? TRADITIONAL : ENHANCED;
}

void vtkPolycubeLabelOptimizer::SetSeed(int seed)
{
  // The core's 64-bit seed holds the 32-bit value (negative seeds as their unsigned pattern).
  A::SetOption(this, this->Options.seed, static_cast<std::uint64_t>(static_cast<unsigned int>(seed)));
}

int vtkPolycubeLabelOptimizer::GetSeed()
{
  return static_cast<int>(static_cast<unsigned int>(this->Options.seed));
}

void vtkPolycubeLabelOptimizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ValidityMode: " << (this->GetValidityMode() == TRADITIONAL ? "Traditional" : "Enhanced") << "\n";
  os << indent << "PopulationSize: " << this->GetPopulationSize() << "\n";
  os << indent << "OffspringCount: " << this->GetOffspringCount() << "\n";
  os << indent << "MaximumGenerations: " << this->GetMaximumGenerations() << "\n";
  os << indent << "StallGenerations: " << this->GetStallGenerations() << "\n";
  os << indent << "InvalidStallGenerations: " << this->GetInvalidStallGenerations() << "\n";
  os << indent << "Restarts: " << this->GetRestarts() << "\n";
  os << indent << "RestartStallGenerations: " << this->GetRestartStallGenerations() << "\n";
  os << indent << "ValidityWeight: " << this->GetValidityWeight() << "\n";
  os << indent << "DistortionWeight: " << this->GetDistortionWeight() << "\n";
  os << indent << "FidelityWeight: " << this->GetFidelityWeight() << "\n";
  os << indent << "CompactnessWeight: " << this->GetCompactnessWeight() << "\n";
  os << indent << "MaximumMutations: " << this->GetMaximumMutations() << "\n";
  os << indent << "MaximumMutationRadius: " << this->GetMaximumMutationRadius() << "\n";
  os << indent << "CrossoverProbability: " << this->GetCrossoverProbability() << "\n";
  os << indent << "CornerMergeProbability: " << this->GetCornerMergeProbability() << "\n";
  os << indent << "Seed: " << this->GetSeed() << "\n";
  os << indent << "NumberOfThreads: " << this->GetNumberOfThreads() << "\n";
  os << indent << "DistortionInSearch: " << (this->GetDistortionInSearch() ? "On" : "Off") << "\n";
  os << indent << "RequireRealisable: " << (this->GetRequireRealisable() ? "On" : "Off") << "\n";
  os << indent << "GeneralValence: " << (this->GetGeneralValence() ? "On" : "Off") << "\n";
  os << indent << "RepairTurningBoundaries: " << (this->GetRepairTurningBoundaries() ? "On" : "Off") << "\n";
  os << indent << "RepairFacingAway: " << (this->GetRepairFacingAway() ? "On" : "Off") << "\n";
  os << indent << "RepairChartOverlaps: " << (this->GetRepairChartOverlaps() ? "On" : "Off") << "\n";
  os << indent << "ProxyTriangles: " << this->GetProxyTriangles() << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
}
