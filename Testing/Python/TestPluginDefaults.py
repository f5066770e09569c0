"""Every default the plugin XML states equals the default of the filter it configures: for each
SourceProxy of Plugin/*.xml, a default-constructed instance of its class (the Python-wrapped
module, no plugin) must return, from the getter of every property's setter command, the XML's
default_values. The filters take their defaults from the core's Options structs, so this ties
the XML (what the GUI and pvpython start from) to the one place the defaults are written. It
also checks that PrintSelf names every such property.

ctest puts the build tree's `polycube` package on PYTHONPATH (see Testing/Integration)."""
import glob
import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, parse_arguments

args = parse_arguments()
import polycube  # noqa: E402

plugin_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Plugin")
checked = 0
for path in sorted(glob.glob(os.path.join(plugin_dir, "*.xml"))):
    for proxy in ElementTree.parse(path).getroot().iter("SourceProxy"):
        cls = getattr(polycube, proxy.get("class"))
        instance = cls()
        description = str(instance)
        for prop in proxy:
            command, default = prop.get("command"), prop.get("default_values")
            if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty") or \
                    not command or default is None or not command.startswith("Set") or \
                    prop.get("number_of_elements", "1") != "1":
                continue
            getter = getattr(instance, "Get" + command[3:])
            got = getter()
            if prop.tag == "IntVectorProperty":
                same = int(got) == int(default)
            elif prop.tag == "DoubleVectorProperty":
                same = abs(float(got) - float(default)) <= 1e-12 * max(1.0, abs(float(default)))
            else:
                same = str(got) == default
            check(same, "%s %s: XML default %s, filter default %s (%s)"
                  % (proxy.get("name"), prop.get("name"), default, got, os.path.basename(path)))
            check(command[3:] + ":" in description, "%s's PrintSelf prints %s" % (proxy.get("class"), command[3:]))
            checked += 1
check(checked >= 50, "%d property defaults checked" % checked)
print("all checks passed")
