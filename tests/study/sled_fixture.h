// The README's sled (1000 lbm braked by a constant 500 lbf from 100 ft/s: it stops after
// V0^2/g = 310.8095 ft, in V0/(0.5 g) = 6.21619 s) as files for the study tests: the diagram, a
// base case whose metrics are a file of their own, and a case extending the base.
#pragma once

#include <string>

#include "tests/test_support.h"

namespace skidflow::test {

struct SledFiles {
  std::string folder, diagram, base, metrics, derived;

  static std::string DiagramText(const std::string& force) {
    return R"({"name": "sled", "title": "sled", "source": "README walk-through",
      "interface": {"inputs": [], "outputs": [{"name": "V", "unit": "ft/s"}, {"name": "X", "unit": "ft"}]},
      "parameters": {"M": {"value": 1000, "unit": "lbm", "source": "test"},
                     "F": {"value": )" + force + R"(, "unit": "lbf", "source": "test"},
                     "V0": {"value": 100, "unit": "ft/s", "source": "test"}},
      "blocks": [{"id": "1", "type": "function", "out": "VD", "unit": "ft/s^2", "expr": "-F/M"},
                 {"id": "2", "type": "integrator", "out": "V", "in": "VD", "initial": "V0"},
                 {"id": "3", "type": "integrator", "out": "X", "in": "V", "initial": 0}]})";
  }
  static std::string MetricsText(const std::string& take) {
    return R"([{"id": "DIST", "name": "stopping distance", "signal": "X", "take": ")" + take + R"(", "unit": "ft"}])";
  }
  static std::string BaseText(const std::string& t_end) {
    return R"({"name": "sled_stop", "title": "the sled braked to a stop", "modules": [{"instance": "sled", "diagram": "sled.json"}],
      "run": {"solver": "dopri5", "t_end": )" + t_end + R"(, "stop": "V <= 0[ft/s]"},
      "metrics": "metrics.json"})";
  }

  explicit SledFiles(const std::string& f) : folder(f) {
    diagram = WriteFile(folder, "sled.json", DiagramText("500"));
    metrics = WriteFile(folder, "metrics.json", MetricsText("final"));
    base = WriteFile(folder, "base.json", BaseText("20"));
    derived = WriteFile(folder, "derived.json", R"({"extends": "base.json", "name": "sled_derived"})");
  }
};

}  // namespace skidflow::test
