#include "pqPolycubeAutoStart.h"

#include <pqActiveObjects.h>
#include <pqCoreUtilities.h>
#include <pqDataRepresentation.h>
#include <pqOutputPort.h>
#include <pqPipelineFilter.h>
#include <pqPipelineSource.h>
#include <pqPropertiesPanel.h>
#include <pqView.h>

#include <vtkNew.h>
#include <vtkPVXMLElement.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMParaViewPipelineControllerWithRendering.h>
#include <vtkSMProxy.h>
#include <vtkSMSettings.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMTransferFunctionPresets.h>
#include <vtkSMViewProxy.h>

#include <QWidget>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
constexpr const char* LabelPreset = "Polycube Labels";
constexpr const char* ChartPreset = "Polycube Charts";
constexpr const char* CornerPreset = "Polycube Corners";
constexpr const char* ResidualPreset = "Polycube Loop Residual";

// Charts get distinct colours by id; neighbouring ids differ strongly (12 qualitative colours,
// ColorBrewer "Paired"/"Set3"-like), repeated for ids beyond 12. Charts of one model number in
// the tens to hundreds.
constexpr int ChartIdsCovered = 1024;
constexpr double ChartColors[12][3] = { { 0.12, 0.47, 0.71 }, { 1.0, 0.5, 0.05 }, { 0.17, 0.63, 0.17 },
  { 0.84, 0.15, 0.16 }, { 0.58, 0.4, 0.74 }, { 0.55, 0.34, 0.29 }, { 0.89, 0.47, 0.76 }, { 0.5, 0.5, 0.5 },
  { 0.74, 0.74, 0.13 }, { 0.09, 0.75, 0.81 }, { 0.68, 0.78, 0.91 }, { 1.0, 0.73, 0.47 } };

std::string ChartPresetJson()
{
  std::ostringstream json;
  json << R"({"Name": ")" << ChartPreset << R"(", "Creator": "Polycube", "IndexedColors": [)";
  for (int id = 0; id < ChartIdsCovered; ++id)
  {
    const double* c = ChartColors[id % 12];
    json << (id ? ", " : "") << c[0] << ", " << c[1] << ", " << c[2];
  }
  json << R"(], "Annotations": [)";
  for (int id = 0; id < ChartIdsCovered; ++id)
  {
    json << (id ? ", " : "") << '"' << id << "\", \"" << id << '"';
  }
  json << "]}";
  return json.str();
}

// CornerType of the corners: 3/5/6 for V3/V5/V6, -1 an unclassifiable vertex; the colours of
// the documentation pictures. (The legend lists every annotation, so only these four.)
std::string CornerPresetJson()
{
  std::ostringstream json;
  json << R"({"Name": ")" << CornerPreset << R"(", "Creator": "Polycube",
 "IndexedColors": [0.0, 0.0, 0.0, 0.95, 0.75, 0.1, 0.58, 0.2, 0.7, 0.0, 0.6, 0.6],
 "Annotations": ["-1", "error", "3", "V3", "5", "V5", "6", "V6"]})";
  return json.str();
}

// LoopResidual: n(T1) - n(T3) - 2 n(T4) - 4 delta of a loop; 0 (balanced) in grey, loops with
// corners missing (negative) in blues, with corners to spare (positive) in reds.
std::string ResidualPresetJson()
{
  std::ostringstream json;
  json << R"({"Name": ")" << ResidualPreset << R"(", "Creator": "Polycube", "IndexedColors": [)";
  const int limit = 12;
  for (int r = -limit; r <= limit; ++r)
  {
    const double t = std::min(1.0, std::abs(r) / 4.0);
    const double rgb[3] = { r == 0 ? 0.6 : (r > 0 ? 0.85 : 0.9 - 0.8 * t),
      r == 0 ? 0.6 : 0.9 - 0.75 * t, r == 0 ? 0.6 : (r < 0 ? 0.85 : 0.9 - 0.8 * t) };
    json << (r > -limit ? ", " : "") << rgb[0] << ", " << rgb[1] << ", " << rgb[2];
  }
  json << R"(], "Annotations": [)";
  for (int r = -limit; r <= limit; ++r)
  {
    json << (r > -limit ? ", " : "") << '"' << r << "\", \"" << (r == 0 ? std::string("0 (balanced)") : std::to_string(r))
         << '"';
  }
  json << "]}";
  return json.str();
}

bool IsPolycubeFilter(pqPipelineSource* source)
{
  const char* name = source ? source->getProxy()->GetXMLName() : nullptr;
  return name && std::string(name).rfind("Polycube", 0) == 0 && std::string(source->getProxy()->GetXMLGroup()) == "filters";
}

// Every source connected to `start` through inputs and consumers.
QSet<pqPipelineSource*> ConnectedPipeline(pqPipelineSource* start)
{
  QSet<pqPipelineSource*> seen;
  QList<pqPipelineSource*> stack{ start };
  while (!stack.isEmpty())
  {
    pqPipelineSource* source = stack.takeLast();
    if (!source || seen.contains(source))
    {
      continue;
    }
    seen.insert(source);
    if (auto* filter = qobject_cast<pqPipelineFilter*>(source))
    {
      for (pqOutputPort* input : filter->getInputs())
      {
        stack.append(input->getSource());
      }
    }
    for (pqOutputPort* port : source->getOutputPorts())
    {
      for (pqPipelineSource* consumer : port->getConsumers())
      {
        stack.append(consumer);
      }
    }
  }
  return seen;
}

// The output port whose representation keeps its legend (hint <PolycubeLegend port="N"/>), 0 by
// default.
int LegendPort(pqPipelineSource* source)
{
  int port = 0;
  if (vtkPVXMLElement* hints = source->getProxy()->GetHints())
  {
    if (vtkPVXMLElement* legend = hints->FindNestedElementByName("PolycubeLegend"))
    {
      legend->GetScalarAttribute("port", &port);
    }
  }
  return port;
}

// Output ports not to show on Apply (hints <PolycubeHideOnApply port="N"/>).
QSet<int> HiddenPorts(pqPipelineSource* source)
{
  QSet<int> ports;
  vtkPVXMLElement* hints = source->getProxy()->GetHints();
  for (unsigned int i = 0; hints && i < hints->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* hint = hints->GetNestedElement(i);
    int port = -1;
    if (hint && hint->GetName() && std::string(hint->GetName()) == "PolycubeHideOnApply" &&
      hint->GetScalarAttribute("port", &port))
    {
      ports.insert(port);
    }
  }
  return ports;
}
} // namespace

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
  const std::pair<const char*, std::string> wanted[] = { { LabelPreset, LabelPresetJson() },
    { ChartPreset, ChartPresetJson() }, { CornerPreset, CornerPresetJson() }, { ResidualPreset, ResidualPresetJson() } };
  for (const auto& preset : wanted)
  {
    if (!presets->HasPreset(preset.first))
    {
      presets->AddPreset(preset.first, preset.second);
    }
  }
  // The highest priority among the collections: the maps apply for this session even when the
  // user's settings name others for these arrays; nothing is written to their settings.
  std::ostringstream mapping;
  mapping << R"({"standard_presets": {"PolycubeLabel": ")" << LabelPreset << R"(", "ChartId": ")" << ChartPreset
          << R"(", "CornerType": ")" << CornerPreset << R"(", "LoopResidual": ")" << ResidualPreset << R"("}})";
  vtkSMSettings::GetInstance()->AddCollectionFromString(mapping.str(), 1.0e6);

  if (QWidget* mainWindow = pqCoreUtilities::mainWidget())
  {
    for (pqPropertiesPanel* panel : mainWindow->findChildren<pqPropertiesPanel*>())
    {
      // Connected after ParaView's apply behaviour (registered when the GUI started), so this
      // runs once the new outputs are shown.
      this->connect(panel, SIGNAL(applied(pqProxy*)), SLOT(onApplied(pqProxy*)));
    }
  }
}

void pqPolycubeAutoStart::onApplied(pqProxy* proxy)
{
  auto* source = qobject_cast<pqPipelineSource*>(proxy);
  pqView* view = pqActiveObjects::instance().activeView();
  if (!IsPolycubeFilter(source) || !view || this->Shown.contains(proxy))
  {
    return;
  }
  this->Shown.insert(proxy);
  this->connect(proxy, &QObject::destroyed, this, [this, proxy]() { this->Shown.remove(proxy); });

  bool shownHere = false;
  for (int port = 0; port < source->getNumberOfOutputPorts(); ++port)
  {
    pqDataRepresentation* representation = source->getRepresentation(port, view);
    shownHere = shownHere || (representation && representation->isVisible());
  }
  if (!shownHere)
  {
    return;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* viewProxy = view->getProxy();
  for (pqPipelineSource* other : ConnectedPipeline(source))
  {
    if (other == source)
    {
      continue;
    }
    for (int port = 0; port < other->getNumberOfOutputPorts(); ++port)
    {
      pqDataRepresentation* representation = other->getRepresentation(port, view);
      if (representation && representation->isVisible())
      {
        controller->Hide(vtkSMSourceProxy::SafeDownCast(other->getProxy()), port,
          vtkSMViewProxy::SafeDownCast(viewProxy));
      }
    }
  }
  const int legendPort = LegendPort(source);
  const QSet<int> hiddenPorts = HiddenPorts(source);
  for (int port = 0; port < source->getNumberOfOutputPorts(); ++port)
  {
    pqDataRepresentation* representation = source->getRepresentation(port, view);
    if (!representation)
    {
      continue;
    }
    if (hiddenPorts.contains(port))
    {
      controller->Hide(vtkSMSourceProxy::SafeDownCast(source->getProxy()), port, vtkSMViewProxy::SafeDownCast(viewProxy));
    }
    else if (port != legendPort)
    {
      vtkSMPVRepresentationProxy::SetScalarBarVisibility(representation->getProxy(), viewProxy, false);
    }
  }
  view->render();
}
