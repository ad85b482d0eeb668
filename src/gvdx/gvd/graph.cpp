#include "gvdx/gvd/graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <span>

namespace gvdx {

namespace {

// 8-neighbourhood, counter-clockwise from east; bit k of a mask is neighbour k.
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

struct CrossingTable {
  std::array<std::uint8_t, 256> crossing{};  // 0 -> 1 transitions around the ring
  CrossingTable() {
    for (int m = 0; m < 256; ++m) {
      int c = 0;
      for (int k = 0; k < 8; ++k) c += !((m >> k) & 1) && ((m >> ((k + 1) & 7)) & 1);
      crossing[std::size_t(m)] = std::uint8_t(c);
    }
  }
};
const CrossingTable kTable;

constexpr std::int32_t kLine = -1;
constexpr std::int32_t kVisited = -2;
constexpr std::int32_t kNodeCell = -3;

struct TopoNode {
  std::int32_t rep = 0;  // representative cell (largest clearance)
  double clearance = 0.0;
  GvdNodeKind kind = GvdNodeKind::kEndpoint;
  bool removed = false;
};

struct TopoEdge {
  int a = 0, b = 0;
  std::uint32_t begin = 0, end = 0;  // interior cells in the flat array tcells
  double length = 0.0;               // cells
  bool removed = false;
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) {
    parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    i = parent[std::size_t(i)];
  }
  return i;
}

}  // namespace

struct GvdGraphBuilder::Workspace {
  std::vector<std::int32_t> cells, cluster_cells, tcells;
  std::vector<std::uint32_t> cluster_begin, fill;
  std::vector<TopoNode> tnodes;
  std::vector<TopoEdge> tedges;
  std::vector<int> degree, final_id, parent, comp_of_root;
  std::vector<double> cum;
  std::vector<std::pair<int, int>> short_pairs;
};

GvdGraphBuilder::GvdGraphBuilder() : ws_(std::make_unique<Workspace>()) {}
GvdGraphBuilder::~GvdGraphBuilder() = default;
GvdGraphBuilder::GvdGraphBuilder(GvdGraphBuilder&&) noexcept = default;
GvdGraphBuilder& GvdGraphBuilder::operator=(GvdGraphBuilder&&) noexcept = default;

int GvdGraph::nodeAtIndex(std::int32_t cell_index) const {
  auto it = std::lower_bound(node_lookup_.begin(), node_lookup_.end(),
                             std::pair<std::int32_t, std::int32_t>{cell_index, -1});
  return it != node_lookup_.end() && it->first == cell_index ? it->second : -1;
}

std::vector<int> GvdGraph::nodesIn(const CellBox& box) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (box.contains(nodes_[i].cell)) out.push_back(int(i));
  return out;
}

GvdGraph GvdGraphBuilder::build(const GvdGraphInput& in, const GvdGraphOptions& options,
                                GvdGraph recycle) {
  GvdGraph graph = std::move(recycle);
  graph.nodes_.clear();
  graph.edges_.clear();
  graph.edge_cells_.clear();
  graph.adj_begin_.clear();
  graph.adj_.clear();
  graph.node_lookup_.clear();
  graph.components_ = 0;
  if (!ws_) ws_ = std::make_unique<Workspace>();
  Workspace& ws = *ws_;
  const int w = in.geometry.width(), h = in.geometry.height();
  const std::size_t n = in.geometry.cellCount();
  if (n == 0 || !in.gvd) return graph;
  if (label_.size() != n) label_.assign(n, 0);
  const std::uint8_t* gvd = in.gvd;
  std::int32_t* label = label_.data();

  // 1. The diagram cells (word-at-a-time scan: the diagram is sparse).
  std::vector<std::int32_t>& cells = ws.cells;
  cells.clear();
  {
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, gvd + i, 8);
      word &= 0x0101010101010101ull * 0xFFu;  // any non-zero byte
      while (word) {  // bytes are 0/1: each set byte has exactly its low bit set
        const int byte = __builtin_ctzll(word) >> 3;
        cells.push_back(std::int32_t(i + std::size_t(byte)));
        word &= ~(0xFFull << (8 * byte));
      }
    }
    for (; i < n; ++i)
      if (gvd[i]) cells.push_back(std::int32_t(i));
  }
  if (cells.empty()) return graph;

  if (border_w_ != w || border_h_ != h) {
    border_.assign(n, 0);
    for (int x = 0; x < w; ++x)
      border_[std::size_t(x)] = border_[std::size_t(h - 1) * std::size_t(w) + std::size_t(x)] = 1;
    for (int y = 0; y < h; ++y)
      border_[std::size_t(y) * std::size_t(w)] =
          border_[std::size_t(y) * std::size_t(w) + std::size_t(w - 1)] = 1;
    border_w_ = w;
    border_h_ = h;
  }
  const std::uint8_t* border = border_.data();
  std::int32_t off[8];
  for (int k = 0; k < 8; ++k) off[k] = kDx[k] + kDy[k] * w;
  auto forNeighbours = [&](std::int32_t idx, auto&& f) {
    if (!border[idx]) {
      for (int k = 0; k < 8; ++k) {
        const std::int32_t j = idx + off[k];
        if (gvd[j]) f(j, k);
      }
      return;
    }
    const int x = idx % w, y = idx / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const std::int32_t j = ny * w + nx;
      if (gvd[j]) f(j, k);
    }
  };
  auto maskOf = [&](std::int32_t idx) {
    unsigned m = 0;
    forNeighbours(idx, [&](std::int32_t, int k) { m |= 1u << k; });
    return m;
  };

  // 2. Node cells: crossing number >= 3 (junction) or <= 1 (end point, isolated cell).
  for (std::int32_t c : cells) {
    const unsigned cn = kTable.crossing[maskOf(c)];
    label[c] = (cn >= 3 || cn <= 1) ? kNodeCell : kLine;
    if (cn >= 3) label[c] = kNodeCell - 1;  // -4: junction node cell
  }

  // 3. Adjacent node cells form one node.
  std::vector<TopoNode>& tnodes = ws.tnodes;
  tnodes.clear();
  std::vector<std::int32_t>& cluster_cells = ws.cluster_cells;
  cluster_cells.clear();
  std::vector<std::uint32_t>& cluster_begin = ws.cluster_begin;
  cluster_begin.clear();
  for (std::int32_t c : cells) {
    if (label[c] > kNodeCell) continue;  // line cell or already clustered
    const int k = int(tnodes.size());
    TopoNode node;
    node.rep = c;
    node.clearance = in.clearanceCells(std::size_t(c));
    bool junction = false;
    double best_key = in.clearanceKey(std::size_t(c));
    cluster_begin.push_back(std::uint32_t(cluster_cells.size()));
    std::size_t head = cluster_cells.size();
    junction |= label[c] == kNodeCell - 1;
    label[c] = k;
    cluster_cells.push_back(c);
    while (head < cluster_cells.size()) {
      const std::int32_t cur = cluster_cells[head++];
      const double key = in.clearanceKey(std::size_t(cur));
      if (key > best_key) {
        best_key = key;
        node.rep = cur;
      }
      forNeighbours(cur, [&](std::int32_t j, int) {
        if (label[j] <= kNodeCell) {
          junction |= label[j] == kNodeCell - 1;
          label[j] = k;
          cluster_cells.push_back(j);
        }
      });
    }
    const bool isolated = cluster_cells.size() - cluster_begin.back() == 1 && maskOf(c) == 0;
    node.clearance = in.keyToCells(best_key);
    node.kind = junction   ? GvdNodeKind::kJunction
                : isolated ? GvdNodeKind::kIsolated
                           : GvdNodeKind::kEndpoint;
    tnodes.push_back(node);
  }
  cluster_begin.push_back(std::uint32_t(cluster_cells.size()));

  // 4. Trace the lines between nodes.
  std::vector<TopoEdge>& tedges = ws.tedges;
  tedges.clear();
  std::vector<std::int32_t>& tcells = ws.tcells;  // all traced line cells, edge after edge
  tcells.clear();
  tcells.reserve(cells.size());
  auto cellsOf = [&](const TopoEdge& e) {
    return std::span<const std::int32_t>(tcells.data() + e.begin, tcells.data() + e.end);
  };
  auto trace = [&](int k, std::int32_t first) {
    TopoEdge e;
    e.a = k;
    label[first] = kVisited;
    e.begin = std::uint32_t(tcells.size());
    tcells.push_back(first);
    std::int32_t cur = first;
    bool left_start = false;  // the line has been away from node k (so it may end there)
    for (;;) {
      int end = -1;
      bool adj_k = false;
      std::int32_t next4 = -1, next8 = -1;
      forNeighbours(cur, [&](std::int32_t j, int dir) {
        const std::int32_t l = label[j];
        if (l >= 0) {
          if (l == k)
            adj_k = true;
          else if (end < 0)
            end = l;
        } else if (l == kLine) {
          if (dir % 2 == 0) {
            if (next4 < 0) next4 = j;
          } else if (next8 < 0) {
            next8 = j;
          }
        }
      });
      left_start |= !adj_k;
      if (end < 0 && adj_k && left_start) end = k;
      if (end >= 0) {
        e.b = end;
        break;
      }
      const std::int32_t next = next4 >= 0 ? next4 : next8;
      if (next < 0) {  // dead end (the rest was traced already): make it a node
        const int nk = int(tnodes.size());
        TopoNode node;
        node.rep = cur;
        node.clearance = in.clearanceCells(std::size_t(cur));
        node.kind = GvdNodeKind::kEndpoint;
        tnodes.push_back(node);
        label[cur] = nk;
        tcells.pop_back();
        e.b = nk;
        break;
      }
      label[next] = kVisited;
      tcells.push_back(next);
      cur = next;
    }
    e.end = std::uint32_t(tcells.size());
    tedges.push_back(e);
  };
  const int clusters = int(tnodes.size());
  for (int k = 0; k < clusters; ++k) {
    for (std::uint32_t ci = cluster_begin[std::size_t(k)]; ci < cluster_begin[std::size_t(k) + 1];
         ++ci) {
      const std::int32_t s = cluster_cells[ci];
      forNeighbours(s, [&](std::int32_t j, int) {
        if (label[j] == kLine) trace(k, j);
      });
    }
  }
  // Closed loops without any node: cut them open at one cell.
  for (std::int32_t c : cells) {
    if (label[c] != kLine) continue;
    const int k = int(tnodes.size());
    TopoNode node;
    node.rep = c;
    node.clearance = in.clearanceCells(std::size_t(c));
    node.kind = GvdNodeKind::kSampled;
    tnodes.push_back(node);
    label[c] = k;
    forNeighbours(c, [&](std::int32_t j, int) {
      if (label[j] == kLine) trace(k, j);
    });
  }

  // Edge lengths (cells), from node a's cell through the interior cells to node b's cell.
  auto step = [&](std::int32_t p, std::int32_t q) {
    const std::int32_t d = q > p ? q - p : p - q;
    if (d == 1 || d == w) return 1.0;
    if (d == w + 1 || d == w - 1) return 1.4142135623730951;
    const double dx = p % w - q % w, dy = p / w - q / w;
    return std::sqrt(dx * dx + dy * dy);
  };
  for (TopoEdge& e : tedges) {
    std::int32_t prev = tnodes[std::size_t(e.a)].rep;
    double len = 0.0;
    for (std::int32_t c : cellsOf(e)) {
      len += step(prev, c);
      prev = c;
    }
    e.length = len + step(prev, tnodes[std::size_t(e.b)].rep);
    if (e.a == e.b && e.end - e.begin < 6) e.removed = true;  // not a real loop
  }

  // 5. Spur pruning: never a branch that ends near unknown space.
  std::vector<int>& degree = ws.degree;
  degree.assign(tnodes.size(), 0);
  for (const TopoEdge& e : tedges) {
    if (e.removed) continue;
    ++degree[std::size_t(e.a)];
    ++degree[std::size_t(e.b)];
  }
  // Cells closer than the clearance are free by definition (unknown counts as obstacle), so only
  // the annulus between clearance - 0.5 and clearance + margin is searched.
  auto nearUnknown = [&](const TopoNode& node) {
    if (!in.unknown) return false;
    const double R = node.clearance + options.unknown_margin_cells;
    const double rin = std::max(0.0, node.clearance - 0.5);
    const int ri = int(std::ceil(R));
    const int x = node.rep % w, y = node.rep / w;
    auto check = [&](int yy, int xa, int xb) {
      for (int xx = std::max(xa, 0); xx <= std::min(xb, w - 1); ++xx)
        if (in.unknown[std::size_t(yy) * std::size_t(w) + std::size_t(xx)]) return true;
      return false;
    };
    for (int dy = -ri; dy <= ri; ++dy) {
      const int yy = y + dy;
      if (yy < 0 || yy >= h) continue;
      const double o2 = R * R - double(dy) * dy;
      if (o2 < 0) continue;
      const int dxo = int(std::floor(std::sqrt(o2)));
      const double i2 = rin * rin - double(dy) * dy;
      const int dxi = i2 > 0 ? int(std::ceil(std::sqrt(i2))) - 1 : -1;
      if (check(yy, x - dxo, x - dxi - 1) || check(yy, x + dxi + 1, x + dxo)) return true;
    }
    return false;
  };
  if (options.spur_factor > 0.0) {
    for (TopoEdge& e : tedges) {
      if (e.removed || e.a == e.b) continue;
      for (int side = 0; side < 2; ++side) {
        const int end = side ? e.b : e.a, base = side ? e.a : e.b;
        TopoNode& en = tnodes[std::size_t(end)];
        if (degree[std::size_t(end)] != 1 || degree[std::size_t(base)] < 3) continue;
        if (e.length > options.spur_factor * tnodes[std::size_t(base)].clearance) continue;
        if (nearUnknown(en)) continue;
        e.removed = true;
        en.removed = true;
        --degree[std::size_t(base)];
        --degree[std::size_t(end)];
        break;
      }
    }
  }

  // 6. Final nodes: kept topological nodes, then nodes sampled along the edges.
  const GridGeometry& geo = in.geometry;
  const double res = geo.resolution();
  std::vector<int>& final_id = ws.final_id;
  final_id.assign(tnodes.size(), -1);
  auto addNode = [&](std::int32_t cell, double clearance_cells, GvdNodeKind kind) {
    GvdNode node;
    node.cell = geo.cellAt(std::size_t(cell));
    node.position = geo.centerOf(node.cell);
    node.radius_m = clearance_cells * res;
    node.kind = kind;
    graph.nodes_.push_back(node);
    return int(graph.nodes_.size()) - 1;
  };
  for (std::size_t k = 0; k < tnodes.size(); ++k) {
    if (tnodes[k].removed) continue;
    final_id[k] = addNode(tnodes[k].rep, tnodes[k].clearance, tnodes[k].kind);
  }
  const double spacing_cells = std::max(1.0, options.node_spacing_m / res);
  std::vector<double>& cum = ws.cum;
  std::vector<std::pair<int, int>>& short_pairs = ws.short_pairs;  // parallel-edge artefacts
  short_pairs.clear();
  auto addEdge = [&](int a, int b, double len, double minc, std::uint32_t cb, std::uint32_t ce) {
    GvdEdge e;
    e.a = a;
    e.b = b;
    e.length_m = len * res;
    e.min_clearance_m = minc * res;
    e.cells_begin = cb;
    e.cells_end = ce;
    graph.edges_.push_back(e);
  };
  for (const TopoEdge& e : tedges) {
    if (e.removed) continue;
    const int fa = final_id[std::size_t(e.a)], fb = final_id[std::size_t(e.b)];
    if (fa < 0 || fb < 0) continue;
    if (e.length < 2.5 && e.a != e.b) {
      const std::pair<int, int> key{std::min(fa, fb), std::max(fa, fb)};
      if (std::find(short_pairs.begin(), short_pairs.end(), key) != short_pairs.end()) continue;
      short_pairs.push_back(key);
    }
    const std::span<const std::int32_t> ecells = cellsOf(e);
    const std::size_t m = ecells.size();
    cum.assign(m, 0.0);
    std::int32_t prev = tnodes[std::size_t(e.a)].rep;
    double acc = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      acc += step(prev, ecells[i]);
      cum[i] = acc;
      prev = ecells[i];
    }
    int pieces = std::max(1, int(std::ceil(e.length / spacing_cells - 1e-9)));
    if (e.a == e.b) pieces = std::max(pieces, 3);
    pieces = std::min<int>(pieces, int(m) + 1);
    int from = fa;
    double from_len = 0.0;
    std::uint32_t cb = std::uint32_t(graph.edge_cells_.size());
    int made = 1;
    // Bottleneck by the clearance key (squared distance when exact: no square roots per cell).
    double minkey = in.clearanceKey(std::size_t(tnodes[std::size_t(e.a)].rep));
    for (std::size_t i = 0; i < m; ++i) {
      const double key = in.clearanceKey(std::size_t(ecells[i]));
      minkey = std::min(minkey, key);
      const double target = e.length * made / pieces;
      if (made < pieces && cum[i] >= target) {
        const double cl = in.keyToCells(key);
        const int nid = addNode(ecells[i], cl, GvdNodeKind::kSampled);
        addEdge(from, nid, cum[i] - from_len, in.keyToCells(minkey), cb,
                std::uint32_t(graph.edge_cells_.size()));
        from = nid;
        from_len = cum[i];
        minkey = key;
        cb = std::uint32_t(graph.edge_cells_.size());
        ++made;
        continue;
      }
      graph.edge_cells_.push_back(ecells[i]);
    }
    minkey = std::min(minkey, in.clearanceKey(std::size_t(tnodes[std::size_t(e.b)].rep)));
    if (from == fb && cb == graph.edge_cells_.size()) continue;  // degenerate loop piece
    addEdge(from, fb, e.length - from_len, in.keyToCells(minkey), cb,
            std::uint32_t(graph.edge_cells_.size()));
  }

  // 7. Components, adjacency, cell lookup.
  const std::size_t nn = graph.nodes_.size();
  std::vector<int>& parent = ws.parent;
  parent.resize(nn);
  std::iota(parent.begin(), parent.end(), 0);
  for (const GvdEdge& e : graph.edges_) {
    const int ra = findRoot(parent, e.a), rb = findRoot(parent, e.b);
    if (ra != rb) parent[std::size_t(ra)] = rb;
  }
  std::vector<int>& comp_of_root = ws.comp_of_root;
  comp_of_root.assign(nn, -1);
  int comps = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    const int r = findRoot(parent, int(i));
    if (comp_of_root[std::size_t(r)] < 0) comp_of_root[std::size_t(r)] = comps++;
    graph.nodes_[i].component = comp_of_root[std::size_t(r)];
  }
  graph.components_ = comps;
  graph.adj_begin_.assign(nn + 1, 0);
  for (const GvdEdge& e : graph.edges_) {
    ++graph.adj_begin_[std::size_t(e.a) + 1];
    if (e.b != e.a) ++graph.adj_begin_[std::size_t(e.b) + 1];
  }
  for (std::size_t i = 0; i < nn; ++i) graph.adj_begin_[i + 1] += graph.adj_begin_[i];
  graph.adj_.resize(graph.adj_begin_[nn]);
  std::vector<std::uint32_t>& fill = ws.fill;
  fill.assign(graph.adj_begin_.begin(), graph.adj_begin_.end() - 1);
  for (std::size_t ei = 0; ei < graph.edges_.size(); ++ei) {
    const GvdEdge& e = graph.edges_[ei];
    graph.adj_[fill[std::size_t(e.a)]++] = std::uint32_t(ei);
    if (e.b != e.a) graph.adj_[fill[std::size_t(e.b)]++] = std::uint32_t(ei);
  }
  graph.node_lookup_.reserve(nn);
  for (std::size_t i = 0; i < nn; ++i)
    graph.node_lookup_.emplace_back(std::int32_t(geo.index(graph.nodes_[i].cell)), std::int32_t(i));
  std::sort(graph.node_lookup_.begin(), graph.node_lookup_.end());
  return graph;
}

}  // namespace gvdx
