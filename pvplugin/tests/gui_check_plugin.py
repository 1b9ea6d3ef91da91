"""Run check_plugin_loads.py inside the ParaView GUI: paraview --script=gui_check_plugin.py --exit
(PV_PLUGIN_PATH must point at the plugin). Prints '0 failure(s)' on success."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.environ["SPLAT_TESTS_DIR"])
import check_plugin_loads  # noqa: E402

check_plugin_loads.main(["--preloaded"])
