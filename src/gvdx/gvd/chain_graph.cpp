#include "gvdx/gvd/chain_graph.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <limits>

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A monotone priority queue (a radix heap): Dijkstra never pushes a key below the last one
// popped, and non-negative doubles order as their bit patterns do. Bucket 0 holds the keys
// equal to the last popped; bucket b > 0 those whose highest bit differing from it is bit b - 1.
// A pop that finds bucket 0 empty spreads the first non-empty bucket over the lower ones, so an
// item moves at most 64 times, and most moves stay in cache, where a binary heap's sift-down
// through a heap of thousands of hubs does not (a third of the search's time on 60,000 nodes).
class RadixHeap {
 public:
  using Item = std::pair<double, std::int32_t>;
  bool empty() const { return size_ == 0; }
  /// key >= 0 and >= the last key popped.
  void push(Item item) {
    assert(item.first >= 0.0);  // a negative key's sign bit would sort it last
    const std::uint64_t k = std::bit_cast<std::uint64_t>(item.first + 0.0);  // -0 as +0
    buckets_[bucketOf(k)].push_back({k, item.second});
    ++size_;
  }
  /// An item with the least key.
  Item pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      last_ = buckets_[b].front().key;
      for (const Slot& s : buckets_[b]) last_ = std::min(last_, s.key);
      for (const Slot& s : buckets_[b]) buckets_[bucketOf(s.key)].push_back(s);
      buckets_[b].clear();
    }
    const Slot s = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<double>(s.key), s.node};
  }

 private:
  struct Slot {
    std::uint64_t key;
    std::int32_t node;
  };
  std::size_t bucketOf(std::uint64_t key) const {
    return key == last_ ? 0 : std::size_t(64 - std::countl_zero(key ^ last_));
  }
  std::array<std::vector<Slot>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace

// What the construction reads besides the graph: per node, whether it is a hub and its first
// two passable edges (an interior node's two), gathered in one pass over the edges; per edge,
// whether a chain took it.
struct ChainGraph::Build {
  std::vector<std::uint8_t> hub;
  std::vector<std::array<std::uint32_t, 2>> two;
  std::vector<std::uint8_t> edge_done;
};

ChainGraph::ChainGraph(const GvdGraph& graph, double min_clearance_m)
    : min_clearance_m_(min_clearance_m) {
  const int n = int(graph.nodeCount());
  position_of_.assign(std::size_t(n), -1);
  Build b = gather(graph);
  begin_.push_back(0);
  const auto traceAll = [&](int u) {
    for (std::uint32_t e : graph.incident(u))
      if (!b.edge_done[e] && passable(graph.edges()[e])) trace(graph, b, u, e);
  };
  for (int u = 0; u < n; ++u)
    if (b.hub[std::size_t(u)]) traceAll(u);
  // A loop of two-edge nodes with no hub on it: its first node becomes one.
  for (int u = 0; u < n; ++u)
    if (position_of_[std::size_t(u)] < 0 && !b.hub[std::size_t(u)]) {
      b.hub[std::size_t(u)] = 1;
      traceAll(u);
    }
  for (int u = 0; u < n; ++u) place(u, b.hub);  // hubs no passable edge reaches
  groupChainEnds();
}

ChainGraph::Build ChainGraph::gather(const GvdGraph& graph) const {
  const std::size_t n = graph.nodeCount();
  constexpr std::uint8_t kMany = 3;  // three or more passable edges, or a loop edge
  std::vector<std::uint8_t> degree(n, 0);
  Build b{{},
          std::vector<std::array<std::uint32_t, 2>>(n),
          std::vector<std::uint8_t>(graph.edgeCount(), 0)};
  const auto add = [&](int u, std::uint32_t e) {
    std::uint8_t& d = degree[std::size_t(u)];
    if (d < 2) b.two[std::size_t(u)][d] = e;
    d = std::uint8_t(std::min<int>(d + 1, kMany));
  };
  for (std::uint32_t e = 0; e < graph.edgeCount(); ++e) {
    const GvdEdge& edge = graph.edges()[e];
    if (!passable(edge)) continue;
    if (edge.a == edge.b) {
      degree[std::size_t(edge.a)] = kMany;
      continue;
    }
    add(edge.a, e);
    add(edge.b, e);
  }
  b.hub.resize(n);
  for (std::size_t u = 0; u < n; ++u) b.hub[u] = degree[u] != 2;
  return b;
}

std::int32_t ChainGraph::place(int node, const std::vector<std::uint8_t>& hub) {
  std::int32_t& p = position_of_[std::size_t(node)];
  if (p >= 0) return p;
  p = std::int32_t(node_at_.size());
  node_at_.push_back(node);
  hub_flags_.push_back(hub[std::size_t(node)] ? kHub : 0);
  hub_count_ += hub[std::size_t(node)];
  chain_of_.push_back(-1);
  step_of_.push_back(0);
  return p;
}

void ChainGraph::groupChainEnds() {
  const std::size_t chains = first_.size();
  const auto last = [&](std::size_t c) { return steps_[begin_[c + 1] - 1].node; };
  std::vector<std::uint32_t> count(node_at_.size() + 1, 0);
  for (std::size_t c = 0; c < chains; ++c) {
    ++count[std::size_t(first_[c]) + 1];
    ++count[std::size_t(last(c)) + 1];
  }
  for (std::size_t p = 0; p + 1 < count.size(); ++p) count[p + 1] += count[p];
  ends_begin_ = count;
  ends_.resize(2 * chains);
  for (std::size_t c = 0; c < chains; ++c) {  // a loop chain ends twice at its hub
    ends_[count[std::size_t(first_[c])]++] = {std::int32_t(c), true};
    ends_[count[std::size_t(last(c))]++] = {std::int32_t(c), false};
  }
}

void ChainGraph::trace(const GvdGraph& graph, Build& b, int from, std::uint32_t edge) {
  const auto chain = std::int32_t(first_.size());
  first_.push_back(place(from, b.hub));
  int u = from;
  for (;;) {
    b.edge_done[edge] = 1;
    const GvdEdge& e = graph.edges()[edge];
    const int v = graph.other(e, u);
    const std::int32_t p = place(v, b.hub);
    steps_.push_back({e.length_m, p});
    if (b.hub[std::size_t(v)]) break;
    chain_of_[std::size_t(p)] = chain;
    step_of_[std::size_t(p)] = std::uint32_t(steps_.size() - 1);
    const auto& two = b.two[std::size_t(v)];  // an interior node's two passable edges
    edge = two[0] == edge ? two[1] : two[0];
    u = v;
  }
  begin_.push_back(std::uint32_t(steps_.size()));
}

// One search's state: Dijkstra over the hubs (and the seeds and wanted nodes), walking chains;
// by position.
struct ChainGraph::Search {
  const ChainGraph& g;
  std::vector<std::uint8_t> flags;  // kHub, kWanted
  std::vector<double> dist;
  RadixHeap heap;

  /// Offers distance d to position v; false when it is no shorter (the walk ends there).
  bool reach(std::int32_t v, double d) {
    if (!(d < dist[std::size_t(v)])) return false;
    dist[std::size_t(v)] = d;
    if (flags[std::size_t(v)]) heap.push({d, v});
    return true;
  }
  /// From the node before step k of chain c, at distance d, towards the chain's last node.
  void forward(std::size_t c, std::size_t k, double d) {
    for (; k < g.begin_[c + 1]; ++k) {
      d += g.steps_[k].length_m;
      if (!reach(g.steps_[k].node, d)) return;
    }
  }
  /// From step k's node of chain c, at distance d, towards the chain's first node.
  void backward(std::size_t c, std::size_t k, double d) {
    for (;; --k) {
      d += g.steps_[k].length_m;
      const bool first = k == g.begin_[c];
      if (!reach(first ? g.first_[c] : g.steps_[k - 1].node, d) || first) return;
    }
  }
  void settle(std::int32_t u, double d) {
    const std::size_t i = std::size_t(u);
    if (!(g.hub_flags_[i] & kHub)) {
      const std::size_t c = std::size_t(g.chain_of_[i]), k = g.step_of_[i];
      forward(c, k + 1, d);
      backward(c, k, d);
      return;
    }
    for (std::uint32_t e = g.ends_begin_[i]; e < g.ends_begin_[i + 1]; ++e) {
      const std::size_t c = std::size_t(g.ends_[e].chain);
      if (g.ends_[e].at_start)
        forward(c, g.begin_[c], d);
      else
        backward(c, g.begin_[c + 1] - 1, d);
    }
  }
};

std::vector<double> ChainGraph::search(Seeds seeds, std::vector<std::uint8_t> flags,
                                       std::size_t left) const {
  Search s{*this, std::move(flags), std::vector<double>(node_at_.size(), kInf), {}};
  for (const auto& [node, d] : seeds) {
    const std::int32_t p = position_of_[std::size_t(node)];
    if (d < s.dist[std::size_t(p)]) {
      s.dist[std::size_t(p)] = d;
      s.heap.push({d, p});
    }
  }
  while (!s.heap.empty()) {
    const auto [d, u] = s.heap.pop();
    if (d > s.dist[std::size_t(u)]) continue;
    if ((s.flags[std::size_t(u)] & kWanted) && --left == 0) break;
    s.settle(u, d);
  }
  return std::move(s.dist);
}

std::vector<double> ChainGraph::distances(Seeds seeds) const {
  const std::vector<double> by_position = search(seeds, hub_flags_, 0);
  std::vector<double> out(by_position.size());
  for (std::size_t p = 0; p < by_position.size(); ++p)
    out[std::size_t(node_at_[p])] = by_position[p];
  return out;
}

std::vector<double> ChainGraph::distancesTo(Seeds seeds, std::span<const int> nodes) const {
  if (nodes.empty()) return {};
  std::vector<std::uint8_t> flags = hub_flags_;
  std::size_t wanted = 0;
  for (int node : nodes) {
    std::uint8_t& f = flags[std::size_t(position_of_[std::size_t(node)])];
    wanted += (f & kWanted) ? 0 : 1;
    f |= kWanted;
  }
  const std::vector<double> by_position = search(seeds, std::move(flags), wanted);
  std::vector<double> out;
  out.reserve(nodes.size());
  for (int node : nodes) out.push_back(by_position[std::size_t(position_of_[std::size_t(node)])]);
  return out;
}

}  // namespace gvdx
