#include "engine/report/dot_export.h"

#include <map>
#include <set>

namespace skidflow {

namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string BlockNode(int index) { return "b" + std::to_string(index); }
std::string PortNode(const std::string& instance, const std::string& signal, const char* side) {
  return "\"" + Escape(std::string(side) + ":" + instance + ":" + signal) + "\"";
}

std::string Shorten(const std::string& s, std::size_t max) {
  return s.size() <= max ? s : s.substr(0, max - 3) + "...";
}

// Inside its own cluster a signal is shown by its diagram-local name.
std::string Local(const std::string& instance, const std::string& name) {
  std::string prefix = instance + ".";
  if (!instance.empty() && name.compare(0, prefix.size(), prefix) == 0) return name.substr(prefix.size());
  return name;
}

}  // namespace

std::string ModelToDot(const Model& model, const std::string& title) {
  std::string out = "digraph skidflow {\n";
  out += "  graph [rankdir=LR, fontname=\"Helvetica\", label=\"" + Escape(title) + "\", labelloc=t];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=10];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  const auto& blocks = model.blocks();
  // One dashed cluster per instance, its interface ports outside it.
  std::map<std::string, std::vector<int>> by_instance;
  for (std::size_t i = 0; i < blocks.size(); ++i) by_instance[blocks[i]->info().instance].push_back(static_cast<int>(i));
  for (std::size_t k = 0; k < model.instances().size(); ++k) {
    const InstanceInfo& inst = model.instances()[k];
    out += "  subgraph cluster_" + std::to_string(k) + " {\n";
    out += "    style=dashed; label=\"" + Escape((inst.name.empty() ? inst.diagram_name : inst.name) + ": " + inst.title) +
           "\\n" + Escape(inst.source) + "\";\n";
    for (int i : by_instance[inst.name]) {
      const BlockInfo& info = blocks[i]->info();
      std::string output = Local(inst.name, info.output);
      if (blocks[i]->draws_as_integrator()) {
        out += "    " + BlockNode(i) + " [shape=triangle, orientation=270, label=\"" + Escape(info.id) + "\\n" +
               Escape(output) + "\"];\n";
      } else {
        std::string label = info.type == "function"
                                ? Escape(output + " = " + Shorten(info.label, 48))
                                : Escape(output) + "\\n" + Escape(info.type + " " + info.label);
        std::string style = info.provenance == "reconstructed" ? ", style=\"rounded\"" : "";
        out += "    " + BlockNode(i) + " [shape=box" + style + ", label=\"" + Escape(info.id) + "\\n" + label + "\"];\n";
      }
    }
    out += "  }\n";
    for (const std::string& s : inst.inputs)
      out += "  " + PortNode(inst.name, s, "in") + " [shape=plaintext, label=\"" + Escape(s) + "\"];\n";
    for (const std::string& s : inst.outputs)
      out += "  " + PortNode(inst.name, s, "out") + " [shape=plaintext, label=\"" + Escape(s) + "\"];\n";
  }
  // Edges: internal producer -> consumer; interface inputs enter from their port node;
  // interface outputs leave to theirs. Between instances the output port feeds the input port.
  std::map<std::string, std::set<std::string>> inputs_of;   // instance -> global input names
  for (const InstanceInfo& inst : model.instances())
    for (const std::string& s : inst.inputs) inputs_of[inst.name].insert(s);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = *blocks[i];
    for (const Block::Input& in : b.inputs()) {
      const SignalInfo& s = model.signals()[in.slot];
      std::string style = in.feedthrough ? "" : ", style=bold";
      if (inputs_of[b.info().instance].count(s.name))
        out += "  " + PortNode(b.info().instance, s.name, "in") + " -> " + BlockNode(static_cast<int>(i)) + " [label=\"" +
               Escape(Local(b.info().instance, s.name)) + "\"" + style + "];\n";
      else if (s.producer >= 0)
        out += "  " + BlockNode(s.producer) + " -> " + BlockNode(static_cast<int>(i)) + " [label=\"" + Escape(Local(b.info().instance, s.name)) +
               "\"" + style + "];\n";
    }
  }
  for (const InstanceInfo& inst : model.instances())
    for (const std::string& s : inst.outputs) {
      int slot = model.FindSignal(s);
      if (slot >= 0 && model.signals()[slot].producer >= 0)
        out += "  " + BlockNode(model.signals()[slot].producer) + " -> " + PortNode(inst.name, s, "out") + ";\n";
    }
  for (const InstanceInfo& producer : model.instances())
    for (const std::string& s : producer.outputs)
      for (const InstanceInfo& consumer : model.instances())
        if (inputs_of[consumer.name].count(s))
          out += "  " + PortNode(producer.name, s, "out") + " -> " + PortNode(consumer.name, s, "in") +
                 " [style=dashed, arrowhead=none];\n";
  out += "}\n";
  return out;
}

std::string ModulesToDot(const Model& model, const std::string& title) {
  std::string out = "digraph skidflow_modules {\n";
  out += "  graph [rankdir=LR, fontname=\"Helvetica\", label=\"" + Escape(title) + "\", labelloc=t];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=11, shape=box, style=rounded];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  std::map<std::string, std::string> node_of;  // instance name -> node id
  for (std::size_t k = 0; k < model.instances().size(); ++k) {
    const InstanceInfo& inst = model.instances()[k];
    node_of[inst.name] = "m" + std::to_string(k);
    std::string name = inst.name.empty() ? inst.diagram_name : inst.name;
    // The title alone, shortened: the report sections are in the equation view's boundaries.
    out += "  " + node_of[inst.name] + " [label=\"" + Escape(name) + "\\n" + Escape(Shorten(inst.title, 40)) +
           "\", tooltip=\"" + Escape(inst.source) + "\"];\n";
  }
  std::set<std::string> external;
  for (const InstanceInfo& consumer : model.instances())
    for (const std::string& s : consumer.inputs) {
      int slot = model.FindSignal(s);
      if (slot < 0) continue;
      const SignalInfo& signal = model.signals()[static_cast<std::size_t>(slot)];
      std::string label = Escape(s) + (signal.unit.text.empty() || signal.unit.text == "1" ? "" : " [" + Escape(signal.unit.text) + "]");
      std::string from;
      if (signal.producer >= 0 && node_of.count(signal.instance)) {
        from = node_of[signal.instance];
      } else {
        from = "\"external:" + Escape(s) + "\"";
        if (external.insert(s).second) out += "  " + from + " [shape=plaintext, style=\"\", label=\"" + Escape(s) + "\"];\n";
      }
      out += "  " + from + " -> " + node_of[consumer.name] + " [label=\"" + label + "\"];\n";
    }
  out += "}\n";
  return out;
}

}  // namespace skidflow
