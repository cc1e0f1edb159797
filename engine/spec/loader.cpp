#include "engine/spec/loader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include "engine/core/file_access.h"
#include "engine/core/fingerprint.h"
#include "engine/spec/case_inheritance.h"
#include "engine/spec/composite.h"
#include "engine/spec/loader_cache.h"

namespace skidflow {

namespace {

std::string Join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// A parameter value as {"value", "unit"}, so that it keeps its meaning when passed to a part
// whose parameter is declared in another unit.
Json WithUnit(const Json& value, const Unit& unit) {
  if (!value.is_number()) return value;
  return Json{{"value", value}, {"unit", unit.text}};
}

class Loader {
 public:
  Loader(Diagnostics& d, LoaderCache* cache) : d_(d), cache_(cache) {}

  // Reads `path` once; a problem with the file as a whole is reported at `referrer`.
  const Json* Read(const std::string& path, const Location& referrer) {
    auto it = files_.find(path);
    if (it == files_.end()) {
      File file;
      try {
        const std::string text = ReadInputFile(path);  // LoadJsonFile, keeping the text's hash
        if (cache_ != nullptr) {
          file.cached = &cache_->Get(path, text);
          file.hash = file.cached->hash;
          file.json = file.cached->json;
        } else {
          file.hash = Fingerprint(text);
          file.json = std::make_shared<const Json>(ParseJsonText(text, path));
        }
      } catch (const InputError& e) {
        file.problems = e.problems();
      }
      it = files_.emplace(path, std::move(file)).first;
    } else if (it->second.json) {
      return &*it->second.json;
    }
    bool named_by_another = !(referrer.file == path && referrer.pointer.empty());
    for (const Problem& p : it->second.problems) {
      bool whole_file = p.where.file == path && p.where.pointer.empty();
      if (whole_file && named_by_another) d_.Add(referrer, path + ": " + p.message);
      else if (!it->second.reported) d_.Add(p.where, p.message);
    }
    it->second.reported = true;
    return it->second.json ? &*it->second.json : nullptr;
  }

  // Appends `m` to `out` if its file is a diagram, or its parts, flattened, if a composite.
  void AddInstance(ModuleInstance m, const Location& file_referrer, std::vector<ParameterAlias>& aliases,
                   std::vector<ModuleInstance>& out) {
    const Json* json = Read(m.diagram_path, file_referrer);
    if (json == nullptr) return;
    if (!IsCompositeJson(*json)) {
      m.diagram = DiagramOf(m.diagram_path);
      if (m.diagram) out.push_back(std::move(m));
      return;
    }
    std::string identity = FileIdentity(m.diagram_path);
    if (std::find(chain_.begin(), chain_.end(), identity) != chain_.end()) {
      std::string circle;
      for (const std::string& c : chain_) circle += c + " -> ";
      d_.Add(file_referrer, "composites contain each other in a circle: " + circle + identity);
      return;
    }
    const Composite* composite = CompositeOf(m.diagram_path, *json);
    if (composite == nullptr) return;
    chain_.push_back(identity);
    Expand(m, *composite, aliases, out);
    chain_.pop_back();
  }

  // Every file read so far -> its text's fingerprint.
  std::map<std::string, std::string> Hashes() const {
    std::map<std::string, std::string> hashes;
    for (const auto& [path, file] : files_)
      if (file.json) hashes[path] = file.hash;
    return hashes;
  }

 private:
  struct File {
    std::shared_ptr<const Json> json;
    std::string hash;
    LoaderCache::File* cached = nullptr;  // the cache's copy of this file, if a cache is used
    std::vector<Problem> problems;
    bool reported = false;
  };

  // The diagram of file `path`, read already (Read), parsed once per load, or once while its
  // text is unchanged if a cache is used.
  std::shared_ptr<const Diagram> DiagramOf(const std::string& path) {
    auto it = diagrams_.find(path);
    if (it != diagrams_.end()) return it->second;
    const File& file = files_.at(path);
    LoaderCache::File parsed;
    LoaderCache::File& made = file.cached != nullptr ? *file.cached : parsed;
    if (!made.diagram_parsed) {
      try {
        made.diagram = std::make_shared<const Diagram>(ParseDiagram(*file.json, path));
      } catch (const InputError& e) {
        made.diagram_problems = e.problems();
      }
      made.diagram_parsed = true;
    }
    for (const Problem& p : made.diagram_problems) d_.Add(p.where, p.message);
    return diagrams_[path] = made.diagram;
  }

  const Composite* CompositeOf(const std::string& path, const Json& json) {
    auto it = composites_.find(path);
    if (it == composites_.end()) {
      Diagnostics d;
      Composite c = ParseComposite(json, path, d);
      for (const Problem& p : d.problems()) d_.Add(p.where, p.message);
      it = composites_.emplace(path, d.empty() ? std::optional<Composite>(c) : std::nullopt).first;
    }
    return it->second ? &*it->second : nullptr;
  }

  // The interface of a part's file (a diagram's, or a composite's header); nullptr if unreadable.
  const Diagram* InterfaceOf(const std::string& path, const Location& referrer) {
    const Json* json = Read(path, referrer);
    if (json == nullptr) return nullptr;
    if (!IsCompositeJson(*json)) return DiagramOf(path).get();
    const Composite* c = CompositeOf(path, *json);
    return c ? &c->header : nullptr;
  }

  // Flattens composite instance `m` into its parts, bound through its interface to the
  // names `m` binds, with its parameters passed down.
  void Expand(const ModuleInstance& m, const Composite& composite, std::vector<ParameterAlias>& aliases,
              std::vector<ModuleInstance>& out) {
    const Diagram& header = composite.header;
    std::map<std::string, std::string> outer;  // composite interface name -> name outside
    for (const Binding& b : m.bind) {
      if (!header.FindInput(b.local) && !header.FindOutput(b.local))
        d_.Add(b.where, "'" + b.local + "' is not an interface signal of composite " + header.name);
      outer[b.local] = b.global;
    }
    auto name_outside = [&](const std::string& name) {
      if (!header.FindInput(name) && !header.FindOutput(name)) return Join(m.name, name);
      auto it = outer.find(name);
      return it != outer.end() ? it->second : name;
    };
    std::map<std::string, ValueOverride> values;  // composite parameter -> value, passed down
    std::map<std::string, ParameterAlias> passed;
    for (const ParameterDecl& p : header.parameters) {
      values[p.name] = ValueOverride{p.name, WithUnit(p.value, p.unit), p.where};
      passed[p.name] = ParameterAlias{Join(m.name, p.name), {}, p.unit.text};
    }
    for (const ValueOverride& o : m.parameters) {
      const ParameterDecl* p = header.FindParameter(o.name);
      if (p == nullptr) d_.Add(o.where, "composite " + header.name + " (instance " + m.name + ") has no parameter '" + o.name + "'");
      else values[o.name] = ValueOverride{o.name, WithUnit(o.value, p->unit), o.where};
    }
    std::map<std::string, std::string> producer_of;  // composite name -> the part that outputs it
    for (const ModuleInstance& part : composite.parts) {
      Location file_at = part.where;
      file_at.pointer = PointerTo(file_at.pointer, "diagram");
      const Diagram* inner = InterfaceOf(part.diagram_path, file_at);
      if (inner == nullptr) continue;
      ModuleInstance sub;
      sub.name = Join(m.name, part.name);
      sub.diagram_path = part.diagram_path;
      sub.where = part.where;
      std::map<std::string, const Binding*> given;
      for (const Binding& b : part.bind) {
        given[b.local] = &b;
        if (!inner->FindInput(b.local) && !inner->FindOutput(b.local))
          d_.Add(b.where, "'" + b.local + "' is not an interface signal of " + inner->name + " (" + inner->path + ")");
      }
      auto bind = [&](const SignalDecl& s, bool is_output) {
        auto it = given.find(s.name);
        std::string name = it != given.end() ? it->second->global : s.name;
        Location at = it != given.end() ? it->second->where : part.where;
        const SignalDecl* own = header.FindInput(name) ? header.FindInput(name) : header.FindOutput(name);
        if (own != nullptr && own->unit.dimension != s.unit.dimension)
          d_.Add(at, s.name + " of " + part.name + " is " + s.unit.text + " (" + s.unit.dimension.ToString() +
                         ") but composite " + header.name + " declares " + name + " as " + own->unit.text + " (" +
                         own->unit.dimension.ToString() + ")");
        if (is_output && header.FindInput(name))
          d_.Add(at, "'" + name + "' is an input of composite " + header.name + "; " + part.name + " may not output it");
        if (is_output && !producer_of.emplace(name, part.name).second)
          d_.Add(at, "name clash in composite " + header.name + ": '" + name + "' is output by both " +
                         producer_of[name] + " and " + part.name);
        sub.bind.push_back(Binding{s.name, name_outside(name), at});
      };
      for (const SignalDecl& s : inner->inputs) bind(s, false);
      for (const SignalDecl& s : inner->outputs) bind(s, true);
      for (const ValueOverride& o : part.parameters) {
        if (!o.value.is_string()) {
          sub.parameters.push_back(o);
          continue;
        }
        std::string from = o.value.get<std::string>();
        auto it = values.find(from);
        if (it == values.end()) {
          d_.Add(o.where, "'" + from + "' is not a parameter of composite " + header.name);
          continue;
        }
        sub.parameters.push_back(ValueOverride{o.name, it->second.value, it->second.where});
        passed[from].targets.push_back(Join(sub.name, o.name));
      }
      AddInstance(std::move(sub), file_at, aliases, out);
    }
    for (const SignalDecl& o : header.outputs)
      if (!producer_of.count(o.name))
        d_.Add(o.where, "interface output '" + o.name + "' of composite " + header.name + " is output by none of its parts");
    for (auto& [name, alias] : passed) aliases.push_back(alias);
  }

  Diagnostics& d_;
  LoaderCache* cache_;
  std::map<std::string, File> files_;
  std::map<std::string, std::shared_ptr<const Diagram>> diagrams_;
  std::map<std::string, std::optional<Composite>> composites_;
  std::vector<std::string> chain_;  // the composites being expanded, each inside the one before
};

// Puts every location the case holds back where its text was read (the base, the metrics file).
void Relocate(Case& c, const SourcedJson& source) {
  auto at = [&](Location& where) { where = source.Relocate(where); };
  for (ModuleInstance& m : c.modules) {
    at(m.where);
    for (Binding& b : m.bind) at(b.where);
    for (ValueOverride& o : m.parameters) at(o.where);
  }
  for (ValueOverride& o : c.parameters) at(o.where);
  for (ValueOverride& o : c.initial) at(o.where);
  at(c.run.stop_where);
  for (ValueOverride& o : c.run.atol_signals) at(o.where);
  at(c.run.evaluation_where);
  for (RunSettings::TrimStage& s : c.run.trim) at(s.where);
  at(c.record.where);
  for (MetricSpec& m : c.metrics) at(m.where);
}

}  // namespace

Case LoadCase(const std::string& path, LoaderCache* cache) {
  Diagnostics d;
  Loader loader(d, cache);
  SourcedJson source = ReadCaseJson(
      path, [&](const std::string& file, const Location& referrer) { return loader.Read(file, referrer); }, d);
  if (source.json.is_null()) d.ThrowIfAny();  // a file could not be read; else go on, to report all
  Diagnostics parse;
  Case c = ParseCase(source.json, path, parse);
  for (const Problem& p : parse.problems()) d.Add(source.Relocate(p.where), p.message);
  Relocate(c, source);
  std::vector<ModuleInstance> written = std::move(c.modules);
  c.modules.clear();
  for (std::size_t i = 0; i < written.size(); ++i) {
    ModuleInstance& m = written[i];
    if (m.diagram_path.empty()) continue;
    std::string pointer = "/modules/" + std::to_string(i) + "/diagram";
    m.diagram_path = PathRelativeTo(source.FileOf(pointer), m.diagram_path);
    loader.AddInstance(std::move(m), source.Relocate(Location{path, pointer, "", ""}), c.aliases, c.modules);
  }
  d.ThrowIfAny();
  c.file_hashes = loader.Hashes();
  return c;
}

Case SingleDiagramCase(const std::string& diagram_path, LoaderCache* cache) {
  Diagnostics d;
  Loader loader(d, cache);
  Case c;
  c.path = diagram_path;
  c.name = "diagram";
  ModuleInstance m;
  m.name = "";
  m.diagram_path = diagram_path;
  m.where = Location{diagram_path, "", "", ""};
  loader.AddInstance(m, m.where, c.aliases, c.modules);
  d.ThrowIfAny();
  c.file_hashes = loader.Hashes();
  return c;
}

}  // namespace skidflow
