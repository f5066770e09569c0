"""The fixed six-colour table of polycube labels, for ParaView (GUI Python shell, pvpython).

    from polycube.colors import use_label_colors
    use_label_colors()   # every PolycubeLabel colour map from now on uses the table

ParaView's plugin XML cannot carry a colour map, so this registers the table as the preset
"Polycube Labels" and maps the array name PolycubeLabel to it in ParaView's settings
(`standard_presets`), which ParaView consults whenever it creates the colour map of an array.
The same preset is Documentation/PolycubeLabelColors.json, for the GUI's Color Map Editor.
"""
import json
import os
import tempfile

# One colour per label 0..5 (+X, -X, +Y, -Y, +Z, -Z), opposite directions in related hues.
LABEL_COLORS = [(0.84, 0.15, 0.16), (1.0, 0.6, 0.55), (0.17, 0.63, 0.17), (0.6, 0.87, 0.54),
                (0.12, 0.47, 0.71), (0.62, 0.79, 0.91)]
LABEL_NAMES = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]
PRESET_NAME = "Polycube Labels"
LABEL_ARRAY = "PolycubeLabel"


def label_preset():
    """The preset as ParaView's JSON preset format (a list with one categorical preset)."""
    return [{
        "Name": PRESET_NAME,
        "Creator": "Polycube",
        "IndexedColors": [c for color in LABEL_COLORS for c in color],
        "Annotations": [item for i, name in enumerate(LABEL_NAMES) for item in (str(i), name)],
    }]


def apply_label_colors(lut):
    """Makes a colour transfer function proxy categorical with the six label colours."""
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = label_preset()[0]["Annotations"]
    lut.IndexedColors = label_preset()[0]["IndexedColors"]


def use_label_colors(array_name=LABEL_ARRAY):
    """Registers the preset (once) and makes it the default colour map of `array_name`."""
    from paraview import servermanager

    presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
    if not presets.HasPreset(PRESET_NAME):
        handle, path = tempfile.mkstemp(suffix=".json")
        try:
            with os.fdopen(handle, "w") as stream:
                json.dump(label_preset(), stream)
            if not presets.ImportPresets(path):
                raise RuntimeError("ParaView did not import the Polycube label preset")
        finally:
            os.remove(path)
    settings = servermanager.vtkSMSettings.GetInstance()
    # Highest priority among the collections, so a user's setting for this array is overridden
    # only for the session.
    settings.AddCollectionFromString(json.dumps({"standard_presets": {array_name: PRESET_NAME}}), 1.0e6)
