"""The SplatSPH plugin loads (LoadPlugin, or PV_PLUGIN_PATH) and defines documented proxies.

    pvpython|pvbatch check_plugin_loads.py PLUGIN.so      (LoadPlugin)
    pvpython|pvbatch check_plugin_loads.py --preloaded    (PV_PLUGIN_PATH set by the caller)

Checks, from the proxy definitions the server manager holds: every SplatSPH filter exists, sits in
the "SplatSPH" menu category and has a short help; each of its properties has documentation;
the cross section has a plane widget (InteractivePlane group); the fragment metrics and the
phase front have their own named output ports.
"""
import sys

from paraview import servermanager as sm
from paraview import simple as pv

FILTERS = {
    "SplatPhaseFront": ["Front", "Interpolation Grid"],
    "SplatCrossSection": ["Slab", "Thickness Profile"],
    "SplatFragments": ["Particles", "Fragment Metrics"],
    "SplatMetrics": [],
    "SplatMetricsOverTime": [],
}
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def children(element, name):
    return [element.GetNestedElement(i) for i in range(element.GetNumberOfNestedElements())
            if element.GetNestedElement(i).GetName() == name]


def main(argv):
    if argv[:1] != ["--preloaded"]:
        pv.LoadPlugin(argv[0], remote=False)
    defs = sm.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    for name, ports in FILTERS.items():
        xml = defs.GetProxyDefinition("filters", name)
        check(xml is not None, "%s is defined" % name)
        if xml is None:
            continue
        check(hasattr(pv, name), "paraview.simple.%s exists" % name)
        hints = children(xml, "Hints")
        menus = [m.GetAttribute("category") for h in hints for m in children(h, "ShowInMenu")]
        check(menus == ["SplatSPH"], "%s is in the SplatSPH category (%s)" % (name, menus))
        doc = children(xml, "Documentation")
        check(bool(doc) and bool(doc[0].GetAttribute("short_help")), "%s has a short help" % name)
        for kind in ("DoubleVectorProperty", "IntVectorProperty", "InputProperty"):
            for prop in children(xml, kind):
                if prop.GetAttribute("panel_visibility") == "never":
                    continue
                pd = children(prop, "Documentation")
                text = pd[0].GetCharacterData().strip() if pd else ""
                check(len(text) > 20, "%s.%s is documented" % (name, prop.GetAttribute("name")))
        got_ports = [p.GetAttribute("name") for p in children(xml, "OutputPort")]
        check(got_ports == ports, "%s output ports %s" % (name, got_ports))
    xml = defs.GetProxyDefinition("filters", "SplatCrossSection")
    if xml is not None:
        widgets = [g.GetAttribute("panel_widget") for g in children(xml, "PropertyGroup")]
        check("InteractivePlane" in widgets, "SplatCrossSection has a plane widget (%s)" % widgets)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1:]))
