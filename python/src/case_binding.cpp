#include "python/src/case_binding.h"

#include <algorithm>

#include <pybind11/stl.h>

#include "engine/model/linker.h"
#include "engine/run/recorded_units.h"
#include "engine/report/summary.h"
#include "engine/spec/loader.h"
#include "engine/spec/run_options.h"
#include "python/src/errors.h"

namespace py = pybind11;

namespace skidflow::python {

namespace {

std::shared_ptr<const Model> LinkWith(const Case& c, const std::vector<ValueOverride>& sets) {
  LinkOptions options;
  options.overrides = sets;
  return std::make_shared<const Model>(Link(c, options));
}

py::list ParameterList(const Model& model) {
  py::list out;
  for (const InstanceInfo& inst : model.instances())
    for (const ParameterInfo& p : inst.parameters) {
      py::dict choices;
      for (const auto& [name, value] : p.choices) choices[py::str(name)] = value;
      out.append(py::dict(py::arg("name") = inst.name.empty() ? p.name : inst.name + "." + p.name,
                          py::arg("value") = p.unit.FromInternal(p.value), py::arg("unit") = p.unit.text,
                          py::arg("source") = p.source, py::arg("overridden") = p.overridden,
                          py::arg("choices") = choices));
    }
  return out;
}

py::list SignalList(const Model& model) {
  py::list out;
  for (const SignalInfo& s : model.signals())
    out.append(py::dict(py::arg("name") = s.name, py::arg("unit") = s.unit.text,
                        py::arg("description") = s.description, py::arg("instance") = s.instance,
                        py::arg("interface") = s.interface,
                        py::arg("source") = s.producer < 0 ? std::string("an external input, held at 0")
                                                           : Model::Describe(*model.blocks()[s.producer])));
  return out;
}

}  // namespace

CaseHandle::CaseHandle(const std::string& path, const std::vector<std::string>& sets)
    : path_(path), case_(LoadCase(path)) {
  for (const std::string& text : sets) sets_.push_back(ParseSetArgument(text));
  set_texts_ = sets;
  model_ = LinkWith(case_, sets_);
}

void CaseHandle::Set(const std::string& text) {
  std::vector<ValueOverride> sets = sets_;
  sets.push_back(ParseSetArgument(text));
  model_ = LinkWith(case_, sets);  // throws before anything changed
  sets_ = std::move(sets);
  set_texts_.push_back(text);
}

RunData CaseHandle::Run(const std::vector<std::string>& record, const std::map<std::string, std::string>& units,
                        const std::map<std::string, std::string>& options, double max_recorded_values) const {
  Case c = case_;
  std::vector<CommandLineOption> given;
  for (const auto& [name, text] : options) {
    const RunOption* option = nullptr;
    for (const RunOption& o : RunOptions())
      if (o.name == name) option = &o;
    if (option == nullptr) {
      std::string known;
      for (const RunOption& o : RunOptions()) known += (known.empty() ? "" : ", ") + o.name;
      throw py::type_error("run() got an unknown run option '" + name + "'; the run options are " + known);
    }
    given.push_back(CommandLineOption{option, text});
  }
  std::vector<std::string> notes = ApplyCommandLineOptions(given, c);
  std::shared_ptr<const Model> model = model_;  // kept by this run whatever a set does meanwhile
  // The case's own signals stay recorded (its metrics may read them); `record` adds to them,
  // "VF:kt" as diagram_run's --record. A case that records nothing by name records every
  // interface signal; `record` then names all.
  AddRecordArguments(*model, c.record, record, "record", false);
  std::map<std::string, Unit> checked = CheckUnits(*model, units);
  Json given_options = Json::object();  // as diagram_run's summary records its flags
  const std::vector<std::string> sets = set_texts_;  // a set on another thread may change them
  for (const CommandLineOption& o : given) given_options[FlagOf(*o.option)] = o.text;
  CaseRun run = [&] {
    py::gil_scoped_release released;
    CaseRun done = RunCase(*model, c, max_recorded_values);
    done.summary["inputs"] = RunInputsJson(c, path_, sets, given_options);
    return done;
  }();
  return RunData(std::move(run), checked, std::move(notes));
}

void BindCase(py::module_& m) {
  py::class_<CaseHandle>(m, "CaseHandle", "A loaded, linked case (skidflow.Case wraps it).")
      .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("path"), py::arg("sets"))
      .def("set", &CaseHandle::Set, py::arg("text"))
      .def_property_readonly("sets", &CaseHandle::sets)
      .def_property_readonly("name", [](const CaseHandle& h) { return h.the_case().name; })
      .def_property_readonly("title", [](const CaseHandle& h) { return h.the_case().title; })
      .def_property_readonly("path", [](const CaseHandle& h) { return h.the_case().path; })
      .def("parameters", [](const CaseHandle& h) { return ParameterList(h.model()); })
      .def("signals", [](const CaseHandle& h) { return SignalList(h.model()); })
      .def("run", &CaseHandle::Run, py::arg("record"), py::arg("units"), py::arg("options"),
           py::arg("max_recorded_values"));
}

}  // namespace skidflow::python
