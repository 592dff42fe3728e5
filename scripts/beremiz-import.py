#!/usr/bin/env python3
"""beremiz-import.py BEREMIZ_DIR PROJECT.xml OUT.st - opens a PLCopen TC6 XML project with Beremiz's own
importer (its plcopen/ parser, generated from tc6_xml_v201.xsd, through PLCControler.OpenXMLFile) and
writes the ST program Beremiz generates from it (PLCGenerator), the file the IDE hands to matiec's iec2c.
BEREMIZ_DIR is a checkout of github.com/beremiz/beremiz made by hand outside this repository; run with
a Python that has lxml (docs/PORTABILITY.md). Exit 1 when Beremiz rejects the project or reports errors.
"""
import sys, os, builtins
if len(sys.argv) != 4:
    sys.exit("usage: beremiz-import.py BEREMIZ_DIR PROJECT.xml OUT.st")
if not os.path.isfile(os.path.join(sys.argv[1], "PLCControler.py")):
    sys.exit("error: %s: not a Beremiz checkout (no PLCControler.py)" % sys.argv[1])
sys.path.insert(0, os.path.abspath(sys.argv[1]))
import importlib.abc, importlib.machinery, types

# Stand-in for wxPython: PLCControler imports graphics/controls modules that touch wx at import
# time; the PLCopen parser and the ST generator never use it.
class _Meta(type):
    def __getattr__(cls, n): return _D
    def __iter__(cls): return iter(())
class _D(metaclass=_Meta):
    def __init__(self, *a, **k): pass
    def __getattr__(self, n): return _D()
    def __call__(self, *a, **k): return _D()
    def __iter__(self): return iter(())
    def __or__(self, o): return self
    __ror__ = __and__ = __rand__ = __add__ = __radd__ = __or__
class _WxModule(types.ModuleType):
    def __getattr__(self, n):
        if n.startswith("__"): raise AttributeError(n)
        return _D
class _WxFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, name, path, target=None):
        if name == "wx" or name.startswith("wx."):
            return importlib.machinery.ModuleSpec(name, self, is_package=True)
        return None
    def create_module(self, spec): return _WxModule(spec.name)
    def exec_module(self, module): module.__path__ = []
sys.meta_path.insert(0, _WxFinder())
# graphics.GraphicCommons (drawing constants, imported * by PLCControler, none of them used there)
# pulls in the whole wx GUI (controls/, numpy, matplotlib): an empty module stands in for it.
import graphics
sys.modules["graphics.GraphicCommons"] = types.ModuleType("graphics.GraphicCommons")
builtins.__dict__.setdefault("_", lambda s: s)
from PLCControler import PLCControler
builtins._ = lambda s: s  # Beremiz's translation hook (its i18n setup needs wx)
xml, out = sys.argv[2], sys.argv[3]
c = PLCControler()
err = c.OpenXMLFile(xml)
if err:
    print("error: Beremiz could not load %s: %s" % (xml, err)); sys.exit(1)
print("loaded:", len(c.GetProjectPouNames()), "POUs,", len(c.GetProjectDataTypeNames()), "data types,",
      "configurations", c.GetProjectConfigNames())
text, errors, warnings = c.GenerateProgram(out)
for w in warnings: print("warning:", w)
for e in errors: print("error:", e)
print("generated", out, len(text.splitlines()), "lines")
sys.exit(1 if errors or not text else 0)
