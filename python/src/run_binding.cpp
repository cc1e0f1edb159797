#include "python/src/run_binding.h"

#include <algorithm>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "engine/run/recorded_units.h"
#include "python/src/errors.h"

namespace py = pybind11;

namespace skidflow::python {

RunData::RunData(CaseRun run, const std::map<std::string, Unit>& units, std::vector<std::string> notes)
    : names_(run.result.recording.names), notes_(std::move(notes)), summary_(std::move(run.summary)) {
  // The recording is a row per instant (engine/run/simulation.h); Python reads columns, so they
  // are laid out once here and the rows freed. Every column view shares this one buffer.
  const Recording& recording = run.result.recording;
  rows_ = recording.rows.size();
  columns_.resize(rows_ * names_.size());
  for (std::size_t k = 0; k < names_.size(); ++k) {
    const Unit& recorded = recording.units[k];
    auto asked = units.find(names_[k]);
    // A unit asked for converts through the internal one; none leaves the recorded bits alone.
    const bool convert = asked != units.end() && asked->second.text != recorded.text;
    units_.push_back(convert ? asked->second.text : recorded.text);
    double* column = columns_.data() + k * rows_;
    for (std::size_t i = 0; i < rows_; ++i) {
      const double v = recording.rows[i][k];
      column[i] = convert ? asked->second.FromInternal(recorded.ToInternal(v)) : v;
    }
  }
  for (const auto& [name, unit] : units)
    if (std::find(names_.begin(), names_.end(), name) == names_.end())
      ThrowArgumentError("units['" + name + "']", "'" + name + "' is not recorded; pass it in record=[...]");
}

const double* RunData::Column(const std::string& name) const {
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    std::string recorded;
    for (const std::string& n : names_) recorded += (recorded.empty() ? "" : ", ") + n;
    throw py::key_error("'" + name + "' is not recorded (recorded: " + recorded + ")");
  }
  return columns_.data() + static_cast<std::size_t>(it - names_.begin()) * rows_;
}

std::map<std::string, Unit> CheckUnits(const Model& model, const std::map<std::string, std::string>& asked) {
  Diagnostics d;
  std::map<std::string, Unit> units;
  for (const auto& [name, text] : asked) {
    const Location where{"units['" + name + "'] = '" + text + "'", "", "", ""};
    const int slot = name == "t" ? -1 : model.FindSignal(name);
    if (name != "t" && slot < 0) {
      d.Add(where, "the model has no signal '" + name + "'");
      continue;
    }
    try {  // as a recorded signal's unit is checked (engine/run/recorded_units.h)
      units[name] = RecordingUnit(name, name == "t" ? ParseUnit("s") : model.signals()[slot].unit, text);
    } catch (const std::invalid_argument& e) {
      d.Add(where, e.what());
    }
  }
  d.ThrowIfAny();
  return units;
}

void BindRun(py::module_& m) {
  py::class_<RunData>(m, "RunData", "One run's recording and summary (skidflow.Run wraps it).")
      .def_property_readonly("rows", &RunData::rows)
      .def_property_readonly("names", &RunData::names)
      .def_property_readonly("units", &RunData::unit_texts)
      .def_property_readonly("notes", &RunData::notes)
      .def_property_readonly("summary_json", [](const RunData& r) { return r.summary().dump(); })
      .def(
          "column",
          [](py::object self, const std::string& name) {
            const RunData& run = self.cast<const RunData&>();
            // A view, not a copy: `self` is the array's base, so the buffer lives as long as it.
            py::array_t<double> view({static_cast<py::ssize_t>(run.rows())}, {static_cast<py::ssize_t>(sizeof(double))},
                                     run.Column(name), self);
            view.attr("setflags")(py::arg("write") = false);
            return view;
          },
          py::arg("name"), "The recorded column `name` as a read-only numpy view.");
}

}  // namespace skidflow::python
