#include "pqPolycubeAutoStart.h"

#include <vtkSMSettings.h>
#include <vtkSMTransferFunctionPresets.h>

namespace
{
constexpr const char* PresetName = "Polycube Labels";
}

pqPolycubeAutoStart::pqPolycubeAutoStart(QObject* parent)
  : Superclass(parent)
{
}

const char* pqPolycubeAutoStart::LabelPresetJson()
{
  // Labels 0..5 = +X, -X, +Y, -Y, +Z, -Z; opposite directions in related hues.
  return R"({"Name": "Polycube Labels", "Creator": "Polycube",
 "IndexedColors": [0.84, 0.15, 0.16, 1.0, 0.6, 0.55, 0.17, 0.63, 0.17, 0.6, 0.87, 0.54,
                   0.12, 0.47, 0.71, 0.62, 0.79, 0.91],
 "Annotations": ["0", "+X", "1", "-X", "2", "+Y", "3", "-Y", "4", "+Z", "5", "-Z"]})";
}

void pqPolycubeAutoStart::startup()
{
  vtkSMTransferFunctionPresets* presets = vtkSMTransferFunctionPresets::GetInstance();
  if (!presets->HasPreset(PresetName))
  {
    presets->AddPreset(PresetName, std::string(LabelPresetJson()));
  }
  // The highest priority among the collections: the table applies for this session even when
  // the user's settings name another map for the array; nothing is written to their settings.
  vtkSMSettings::GetInstance()->AddCollectionFromString(
    R"({"standard_presets": {"PolycubeLabel": "Polycube Labels"}})", 1.0e6);
}
