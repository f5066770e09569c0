// pqPolycubeAutoStart: runs when the ParaView GUI loads the plugin and makes the label colour
// table the default colour map of PolycubeLabel, so that a labeled surface shows its six
// directions in fixed colours with a categorical legend without any user step. ParaView 5.11's
// XML hints cannot name a colour map; its settings can (`standard_presets`), which is what
// polycube.colors.use_label_colors() does for pvpython.
#pragma once

#include <QObject>

class pqPolycubeAutoStart : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqPolycubeAutoStart(QObject* parent = nullptr);
  ~pqPolycubeAutoStart() override = default;

  /// Registers the "Polycube Labels" preset (once) and maps the PolycubeLabel array to it.
  void startup();
  void shutdown() {}

  /// The preset as ParaView's JSON preset (one categorical preset); the same table as
  /// polycube/colors.py and Documentation/PolycubeLabelColors.json.
  static const char* LabelPresetJson();

private:
  Q_DISABLE_COPY(pqPolycubeAutoStart)
};
