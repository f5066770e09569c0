// pqPolycubeAutoStart: runs when the ParaView GUI loads the plugin and sets up how the Polycube
// outputs show, without any user step:
// - colour maps by array name (ParaView 5.11's XML hints cannot name a colour map; its settings
//   can, `standard_presets`, which is what polycube.colors.use_label_colors() does for pvpython):
//   PolycubeLabel the six label colours, ChartId and CornerType categorical colours, LoopResidual
//   a categorical map centred on 0 (balanced loops);
// - on the first Apply of a Polycube filter, the newest stage is what the view shows: the other
//   objects of the same pipeline are hidden in that view, outputs named by the XML hint
//   <PolycubeHideOnApply port="N"/> too, and of the filter's outputs only the one its hint
//   <PolycubeLegend port="N"/> names (0 by default) keeps a colour legend.
#pragma once

#include <QObject>
#include <QSet>

class pqProxy;

class pqPolycubeAutoStart : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqPolycubeAutoStart(QObject* parent = nullptr);
  ~pqPolycubeAutoStart() override = default;

  /// Registers the presets (once), maps the arrays to them and watches the properties panels.
  void startup();
  void shutdown() {}

  /// The label preset as ParaView's JSON preset (one categorical preset); the same table as
  /// polycube/colors.py and Documentation/PolycubeLabelColors.json.
  static const char* LabelPresetJson();

private Q_SLOTS:
  /// After ParaView's own apply behaviour has shown a newly applied filter's outputs.
  void onApplied(pqProxy* proxy);

private:
  Q_DISABLE_COPY(pqPolycubeAutoStart)
  /// Proxies whose first Apply has been handled (later Applies leave the view as the user set it).
  QSet<pqProxy*> Shown;
};
