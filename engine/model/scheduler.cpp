#include "engine/model/scheduler.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/topological_sort.hpp>
#include <iterator>

#include "engine/core/error.h"

namespace skidflow {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

// Boost's topological_sort says only "The graph must be a DAG."; this visitor keeps the
// DFS tree and the first back edge, from which the cycle is read.
struct CycleFinder : boost::default_dfs_visitor {
  std::vector<Vertex>* parent;
  std::pair<Vertex, Vertex>* back;
  bool* found;
  void tree_edge(Edge e, const Graph& g) const { (*parent)[boost::target(e, g)] = boost::source(e, g); }
  void back_edge(Edge e, const Graph& g) const {
    if (*found) return;
    *found = true;
    *back = {boost::source(e, g), boost::target(e, g)};
  }
};

std::string Name(const Block& b) {
  std::string s = "block " + b.info().id;
  if (!b.info().eq.empty() && b.info().eq != b.info().id) s += " (eq " + b.info().eq + ")";
  if (!b.info().instance.empty()) s += " of " + b.info().instance;
  return s;
}

}  // namespace

std::vector<int> ScheduleBlocks(const std::vector<std::unique_ptr<Block>>& blocks,
                                const std::vector<int>& producer_of_slot) {
  Graph g(blocks.size());
  for (std::size_t consumer = 0; consumer < blocks.size(); ++consumer)
    for (const Block::Input& in : blocks[consumer]->inputs()) {
      if (!in.feedthrough) continue;
      int producer = producer_of_slot[static_cast<std::size_t>(in.slot)];
      if (producer >= 0) boost::add_edge(static_cast<Vertex>(producer), consumer, g);
    }

  std::vector<Vertex> reversed;
  try {
    boost::topological_sort(g, std::back_inserter(reversed));
  } catch (const boost::not_a_dag&) {
    std::vector<Vertex> parent(blocks.size(), static_cast<Vertex>(-1));
    std::pair<Vertex, Vertex> back{0, 0};
    bool found = false;
    CycleFinder finder;
    finder.parent = &parent;
    finder.back = &back;
    finder.found = &found;
    boost::depth_first_search(g, boost::visitor(finder));
    // The back edge u -> v closes the tree path v -> ... -> u.
    std::vector<Vertex> cycle;
    for (Vertex w = back.first; w != back.second; w = parent[w]) cycle.push_back(w);
    cycle.push_back(back.second);
    std::reverse(cycle.begin(), cycle.end());
    std::string message = "algebraic loop of " + std::to_string(cycle.size()) +
                          " block(s), each output feeding the next directly:";
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const Block& from = *blocks[cycle[i]];
      const Block& to = *blocks[cycle[(i + 1) % cycle.size()]];
      message += "\n  " + Name(from) + " --" + from.info().output + "--> " + Name(to);
    }
    message += "\nhint: an integrator, a lag or a delay on the loop breaks it, as on the analog "
               "patchboard; or solve the equations for one of the signals";
    const Block& first = *blocks[cycle.front()];
    throw InputError({Problem{first.info().where, message}});
  }
  std::vector<int> order;
  for (auto it = reversed.rbegin(); it != reversed.rend(); ++it) order.push_back(static_cast<int>(*it));
  return order;
}

}  // namespace skidflow
