#include "vtkPolycubeLabelOptimizer.h"

#include "LabelOptimizer.h"
#include "ValidityChecker.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <exception>

vtkStandardNewMacro(vtkPolycubeLabelOptimizer);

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
    if (!vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(
          input, this->LabelArrayName.c_str(), mesh, validation, start, error))
    {
      return fail(error);
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, validation);

    polycube::LabelOptimizer::Options options;
    options.validityMode = this->ValidityMode == TRADITIONAL ? polycube::LabelOptimizer::ValidityMode::Traditional
                                                             : polycube::LabelOptimizer::ValidityMode::Enhanced;
    options.populationSize = this->PopulationSize;
    options.offspringCount = this->OffspringCount;
    options.maximumGenerations = this->MaximumGenerations;
    options.stallGenerations = this->StallGenerations;
    options.invalidStallGenerations = this->InvalidStallGenerations;
    options.validityWeight = this->ValidityWeight;
    options.distortionWeight = this->DistortionWeight;
    options.fidelityWeight = this->FidelityWeight;
    options.compactnessWeight = this->CompactnessWeight;
    options.maximumMutations = this->MaximumMutations;
    options.maximumMutationRadius = this->MaximumMutationRadius;
    options.crossoverProbability = this->CrossoverProbability;
    options.seed = static_cast<std::uint64_t>(static_cast<unsigned int>(this->Seed));
    options.numberOfThreads = this->NumberOfThreads;
    options.generalValence = this->GeneralValence;
    options.repairTurningBoundaries = this->RepairTurningBoundaries;
    options.repairFacingAway = this->RepairFacingAway;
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

    vtkPolycubeSurfaceAdapter::CopySurface(
      input, mesh, validation.flippedInward || validation.reorientedConsistently, output);
    output->GetCellData()->RemoveArray(this->LabelArrayName.c_str());
    output->GetCellData()->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray("PolycubeLabel", result.labels));
    polycube::ValidityChecker::Options checkerOptions;
    checkerOptions.generalValence = this->GeneralValence;
    polycube::ValidityChecker checker(checkerOptions);
    vtkPolycubeSurfaceAdapter::AddValidityArrays(checker.Evaluate(mesh, result.labels), output);
    output->GetCellData()->SetActiveScalars("PolycubeLabel");
    vtkFieldData* fields = output->GetFieldData();
    using A = vtkPolycubeSurfaceAdapter;
    A::SetField(fields, "OptimizerFitness", result.fitness.total);
    A::SetField(fields, "OptimizerDistortion", result.fitness.distortion);
    A::SetField(fields, "OptimizerFidelity", result.fitness.fidelity);
    A::SetField(fields, "OptimizerCompactness", result.fitness.compactness);
    A::SetField(fields, "OptimizerGenerations", result.generations);
    A::SetField(fields, "OptimizerEvaluations", static_cast<double>(result.evaluations));
    A::SetField(fields, "OptimizerChangedTriangles", result.changedTriangles);
    A::SetField(fields, "OptimizerTurningBoundaries", result.turningBoundariesAfter);
    A::SetField(fields, "OptimizerRepairedTriangles", result.repairedTriangles);
    A::SetField(fields, "OptimizerFacingAwayRepairs", result.facingAwayClustersRepaired);
    A::SetField(fields, "OptimizerSeconds", result.seconds);
    A::SetField(fields, "OptimizerValid", static_cast<int>(result.valid));

    // The run table, one row per generation.
    table->Initialize();
    const char* names[] = { "Generation", "BestFitness", "ValidityEnergy", "Distortion", "Fidelity", "Compactness",
      "Charts", "Seconds" };
    std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
    for (const char* name : names)
    {
      auto column = vtkSmartPointer<vtkDoubleArray>::New();
      column->SetName(name);
      column->SetNumberOfTuples(static_cast<vtkIdType>(result.history.size()));
      columns.push_back(column);
      table->AddColumn(column);
    }
    for (size_t i = 0; i < result.history.size(); ++i)
    {
      const auto& record = result.history[i];
      const double values[] = { static_cast<double>(record.generation), record.best.total,
        static_cast<double>(record.best.validityEnergy), record.best.distortion, record.best.fidelity,
        record.best.compactness, static_cast<double>(record.best.charts), record.seconds };
      for (size_t c = 0; c < columns.size(); ++c)
      {
        columns[c]->SetValue(static_cast<vtkIdType>(i), values[c]);
      }
    }
    if (!result.valid)
    {
      vtkWarningMacro(<< "no labeling valid by the "
                      << (this->ValidityMode == TRADITIONAL ? "traditional criterion" : "validity theorem")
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

void vtkPolycubeLabelOptimizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ValidityMode: " << (this->ValidityMode == TRADITIONAL ? "Traditional" : "Enhanced") << "\n";
  os << indent << "PopulationSize: " << this->PopulationSize << "\n";
  os << indent << "OffspringCount: " << this->OffspringCount << "\n";
  os << indent << "MaximumGenerations: " << this->MaximumGenerations << "\n";
  os << indent << "StallGenerations: " << this->StallGenerations << "\n";
  os << indent << "InvalidStallGenerations: " << this->InvalidStallGenerations << "\n";
  os << indent << "ValidityWeight: " << this->ValidityWeight << "\n";
  os << indent << "DistortionWeight: " << this->DistortionWeight << "\n";
  os << indent << "FidelityWeight: " << this->FidelityWeight << "\n";
  os << indent << "CompactnessWeight: " << this->CompactnessWeight << "\n";
  os << indent << "MaximumMutations: " << this->MaximumMutations << "\n";
  os << indent << "MaximumMutationRadius: " << this->MaximumMutationRadius << "\n";
  os << indent << "CrossoverProbability: " << this->CrossoverProbability << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "GeneralValence: " << (this->GeneralValence ? "On" : "Off") << "\n";
  os << indent << "RepairTurningBoundaries: " << (this->RepairTurningBoundaries ? "On" : "Off") << "\n";
  os << indent << "RepairFacingAway: " << (this->RepairFacingAway ? "On" : "Off") << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
}
