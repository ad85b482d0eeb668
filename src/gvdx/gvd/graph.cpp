#include "gvdx/gvd/graph.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <span>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {

std::uint64_t GvdGraph::nextGeneration() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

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

// Cell labels. Diagram cells: a node id (>= 0) once clustered or made a node, else one of these;
// cells outside the graph are kNone (update() relies on it to find the old graph's cells).
constexpr std::int32_t kNone = -5;
constexpr std::int32_t kLine = -1;          // line cell, not traced yet
constexpr std::int32_t kVisited = -2;       // traced line cell: edge_of says which edge
constexpr std::int32_t kNodeCell = -3;      // end point cell, not clustered yet
constexpr std::int32_t kJunctionCell = -4;  // junction cell, not clustered yet
bool unclustered(std::int32_t l) {
  return l == kNodeCell || l == kJunctionCell;
}

// Cell kinds by crossing number (what the labels start from).
enum : std::uint8_t { kNotGvd = 0, kKindLine = 1, kKindEnd = 2, kKindJunction = 3 };
std::int32_t labelOfKind(std::uint8_t k) {
  switch (k) {
    case kKindLine:
      return kLine;
    case kKindEnd:
      return kNodeCell;
    case kKindJunction:
      return kJunctionCell;
    default:
      return kNone;
  }
}

struct TopoNode {
  std::int32_t rep = 0;  // representative cell (largest clearance)
  double clearance = 0.0;
  std::uint32_t cells_begin = 0, cells_end = 0;  // in node_cells: breadth-first, lowest index first
  GvdNodeKind kind = GvdNodeKind::kEndpoint;
  bool cluster = false;  // node cells (crossing number != 2); else a line cell made a node
  bool alive = true;
};

// A piece of an edge between two consecutive nodes after sampling; from/to: kFromA, kToB or the
// index of a sampled node of the edge.
constexpr int kEndA = -1, kEndB = -2;
struct Piece {
  int from = kEndA, to = kEndB;
  double length = 0.0, min_clearance = 0.0;      // cells
  std::uint32_t cells_begin = 0, cells_end = 0;  // in tcells (the edge's cells between samples)
};
struct Sample {
  std::int32_t cell = 0;
  double clearance = 0.0;  // cells
};

struct TopoEdge {
  int a = 0, b = 0;
  std::uint32_t begin = 0, end = 0;  // interior cells in tcells
  double length = 0.0;               // cells
  std::uint64_t key = 0;             // launch order of the full extraction
  std::uint32_t samples_begin = 0, samples_end = 0, pieces_begin = 0, pieces_end = 0;
  bool alive = true;
  bool tiny = false;  // a loop too short to be one: ignored, as if never traced
  bool pruned = false;
  bool emitted = false;  // its samples and pieces are in the output graph
};

// Launch order: phase 0 = from clusters (by lowest cell index, breadth-first position, direction),
// phase 1 = loops cut open at their lowest cell index.
std::uint64_t launchKey(int phase, std::int32_t origin, std::uint32_t position, int dir) {
  return (std::uint64_t(phase) << 63) | (std::uint64_t(std::uint32_t(origin)) << 32) |
         (std::uint64_t(position & 0x1FFFFFFFu) << 3) | std::uint64_t(dir);
}

// Calls f(i) for every nonzero byte p[i], i in [begin, end), in increasing order, a word at a time
// (the diagram is sparse: most words are zero).
template <class F>
void forEachSet(const std::uint8_t* p, std::size_t begin, std::size_t end, F&& f) {
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, p + i, 8);
    while (word) {
      const int byte = __builtin_ctzll(word) >> 3;
      f(i + std::size_t(byte));
      word &= ~(0xFFull << (8 * byte));
    }
  }
  for (; i < end; ++i)
    if (p[i]) f(i);
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) {
    parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    i = parent[std::size_t(i)];
  }
  return i;
}

}  // namespace

struct GvdGraphBuilder::State {
  // Persistent topology of the last graph.
  GridGeometry geometry;
  GvdGraphOptions options;
  bool valid = false;
  std::vector<std::int32_t> label, edge_of;
  std::vector<std::uint8_t> kind, mark, border;  // kind: valid on diagram cells only
  std::vector<TopoNode> nodes;
  std::vector<TopoEdge> edges;
  std::vector<std::int32_t> node_cells, tcells;
  std::vector<Sample> samples;
  std::vector<Piece> pieces;
  std::size_t live_nodes = 0, live_edges = 0;
  // node v -> its live edges in launch order: inc[inc_begin[v] ..+ inc_count[v]], room for
  // inc_cap[v]; inc_garbage: dead entries in the pool.
  std::vector<std::uint32_t> inc_begin, inc, inc_count, inc_cap;
  std::size_t inc_garbage = 0;
  std::vector<int> degree;  // live, non-tiny edge ends
  // Scratch.
  const GvdGraphInput* in = nullptr;
  std::int32_t off[8] = {};
  std::vector<std::int32_t> work, dirty;
  // The output graph: which output node each topology node and sample is (-1: none), which output
  // edge each piece is, and back: the owner of each output node (>= 0: a topology node, else
  // -1 - its sample) and edge (its piece). stamp: the last output's GvdGraph::stamp_.
  std::vector<int> node_out, sample_out;
  std::vector<std::uint32_t> piece_out;
  std::vector<std::int64_t> out_node_owner;
  std::vector<std::uint32_t> out_edge_owner;
  std::uint64_t stamp = 0;
  // Scratch.
  struct Spare {  // compactTopology()'s fresh pools
    std::vector<int> new_id, node_out, sample_out;
    std::vector<TopoNode> nodes;
    std::vector<TopoEdge> edges;
    std::vector<std::int32_t> node_cells, tcells;
    std::vector<Sample> samples;
    std::vector<Piece> pieces;
    std::vector<std::uint32_t> piece_out;
  } spare;
  std::vector<int> involved, bases, check_nodes;
  std::vector<std::uint32_t> check_edges, killed_edges;
  std::vector<int> killed_nodes;
  std::vector<std::uint8_t> node_mark, check_mark, edge_mark;
  std::vector<double> cum;
  std::vector<std::uint32_t> fill, out_adj;
  std::vector<std::int32_t> out_cells;

  int w() const { return geometry.width(); }
  int h() const { return geometry.height(); }

  template <class F>
  void forNeighbours(std::int32_t idx, F&& f) const {
    const std::uint8_t* gvd = in->gvd;
    if (!border[std::size_t(idx)]) {
      // The neighbour mask without branches, then its set bits in direction order (the diagram
      // is thin: two or three of them, where a test per direction would mispredict).
      unsigned m = 0;
      for (int k = 0; k < 8; ++k) m |= unsigned(gvd[idx + off[k]]) << k;
      for (; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        f(idx + off[k], k);
      }
      return;
    }
    const int x = idx % w(), y = idx / w();
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w() || ny >= h()) continue;
      const std::int32_t j = ny * w() + nx;
      if (gvd[j]) f(j, k);
    }
  }
  unsigned maskOf(std::int32_t idx) const {
    unsigned m = 0;
    if (!border[std::size_t(idx)]) {  // branch-free: the neighbours are 0/1 bytes
      for (int k = 0; k < 8; ++k) m |= unsigned(in->gvd[idx + off[k]]) << k;
      return m;
    }
    forNeighbours(idx, [&](std::int32_t, int k) { m |= 1u << k; });
    return m;
  }
  // A cell of a 2 x 2 block of diagram cells is a junction whatever its crossing number: the block
  // is where two diagonal branches cross (thinning leaves such blocks nowhere else), each of its
  // cells has crossing number 2, and traced as line cells the block was a loop too short to keep,
  // which cut the branches apart (the graph split where the diagram is connected).
  std::uint8_t kindOf(std::int32_t idx) const {
    const unsigned m = maskOf(idx);
    const unsigned cn = kTable.crossing[m];
    if (cn >= 3 || inFullQuadrant(m)) return kKindJunction;
    return cn <= 1 ? kKindEnd : kKindLine;
  }
  // Whether the cell's E, NE, N (or N, NW, W, ...) neighbours are all set: it is in a 2 x 2 block.
  static bool inFullQuadrant(unsigned m) {
    const unsigned ring = m | (m << 8);  // bits 8.. repeat the ring, for the quadrant S, SE, E
    for (int k = 0; k < 8; k += 2)
      if (((ring >> k) & 7u) == 7u) return true;
    return false;
  }

  // New geometry: every per-cell array afresh.
  void reset(const GvdGraphInput& input, const GvdGraphOptions& opts) {
    geometry = input.geometry;
    options = opts;
    const std::size_t n = geometry.cellCount();
    label.assign(n, kNone);
    edge_of.resize(n);
    kind.assign(n, kNotGvd);
    mark.assign(n, 0);
    border.assign(n, 0);
    const int W = w(), H = h();
    for (int x = 0; x < W; ++x)
      border[std::size_t(x)] = border[std::size_t(H - 1) * std::size_t(W) + std::size_t(x)] = 1;
    for (int y = 0; y < H; ++y)
      border[std::size_t(y) * std::size_t(W)] =
          border[std::size_t(y) * std::size_t(W) + std::size_t(W - 1)] = 1;
    for (int k = 0; k < 8; ++k) off[k] = kDx[k] + kDy[k] * W;
    clearTopology();
    reservePools(n);
    valid = true;
  }
  // Room for the pools to grow into, in proportion to the map: a vector that doubles copies
  // megabytes into fresh pages, milliseconds at once on a large map. Untouched room costs no
  // memory (the pages are mapped only once written).
  void reservePools(std::size_t cells) {
    Spare& c = spare;
    reserveEach(cells / 16, nodes, node_out, edges, c.nodes, c.node_out, c.edges);
    reserveEach(cells / 8, node_cells, samples, sample_out, pieces, piece_out, c.node_cells,
                c.samples, c.sample_out, c.pieces, c.piece_out);
    reserveEach(cells / 4, tcells, c.tcells);
  }
  void clearTopology() {
    node_out.clear();
    sample_out.clear();
    piece_out.clear();
    out_node_owner.clear();
    out_edge_owner.clear();
    nodes.clear();
    edges.clear();
    node_cells.clear();
    tcells.clear();
    samples.clear();
    pieces.clear();
    live_nodes = live_edges = 0;
  }

  std::span<const std::int32_t> cellsOf(const TopoNode& v) const {
    return {node_cells.data() + v.cells_begin, node_cells.data() + v.cells_end};
  }
  std::span<const std::int32_t> cellsOf(const TopoEdge& e) const {
    return {tcells.data() + e.begin, tcells.data() + e.end};
  }
  std::span<const std::uint32_t> incident(int v) const {
    return {inc.data() + inc_begin[std::size_t(v)], inc_count[std::size_t(v)]};
  }

  int addLineNode(std::int32_t cell, GvdNodeKind k) {
    TopoNode node;
    node.rep = cell;
    node.clearance = in->clearanceCells(std::size_t(cell));
    node.kind = k;
    node.cells_begin = std::uint32_t(node_cells.size());
    node_cells.push_back(cell);
    node.cells_end = std::uint32_t(node_cells.size());
    nodes.push_back(node);
    ++live_nodes;
    label[std::size_t(cell)] = int(nodes.size()) - 1;
    return int(nodes.size()) - 1;
  }

  // Adjacent unclustered node cells from c form one node (breadth first).
  void cluster(std::int32_t c) {
    const int k = int(nodes.size());
    TopoNode node;
    node.cluster = true;
    node.rep = c;
    bool junction = label[std::size_t(c)] == kJunctionCell;
    double best_key = in->clearanceKey(std::size_t(c));
    node.cells_begin = std::uint32_t(node_cells.size());
    std::size_t head = node_cells.size();
    label[std::size_t(c)] = k;
    node_cells.push_back(c);
    while (head < node_cells.size()) {
      const std::int32_t cur = node_cells[head++];
      const double key = in->clearanceKey(std::size_t(cur));
      if (key > best_key) {
        best_key = key;
        node.rep = cur;
      }
      forNeighbours(cur, [&](std::int32_t j, int) {
        if (unclustered(label[std::size_t(j)])) {
          junction |= label[std::size_t(j)] == kJunctionCell;
          label[std::size_t(j)] = k;
          node_cells.push_back(j);
        }
      });
    }
    node.cells_end = std::uint32_t(node_cells.size());
    const bool isolated = node.cells_end - node.cells_begin == 1 && maskOf(c) == 0;
    node.clearance = in->keyToCells(best_key);
    node.kind = junction   ? GvdNodeKind::kJunction
                : isolated ? GvdNodeKind::kIsolated
                           : GvdNodeKind::kEndpoint;
    nodes.push_back(node);
    ++live_nodes;
  }

  // Whether a cell of node k is next to cell j.
  bool touches(std::int32_t j, int k) const {
    bool found = false;
    forNeighbours(j, [&](std::int32_t n, int) { found |= label[std::size_t(n)] == k; });
    return found;
  }

  // Traces the line from node k through its neighbour `first` to the next node. Leaving k, a line
  // cell next to k is taken last: where the line turns a corner of k (a staircase of three
  // cells, two of them next to k), stepping along k would cut the corner back into k's next line
  // and strand the cell beyond it, which a later trace then meets as a dead end (a spurious end
  // point, and the connection through the corner lost).
  void trace(int k, std::int32_t first, std::uint64_t key) {
    TopoEdge e;
    e.a = k;
    e.key = key;
    const std::int32_t eid = std::int32_t(edges.size());
    label[std::size_t(first)] = kVisited;
    edge_of[std::size_t(first)] = eid;
    e.begin = std::uint32_t(tcells.size());
    tcells.push_back(first);
    std::int32_t cur = first;
    bool left_start = false;  // the line has been away from node k (so it may end there)
    for (;;) {
      int end = -1;
      bool adj_k = false;
      // Candidates by preference: [0] 4-neighbour, [1] diagonal; [2], [3] the same but next to
      // node k while the line has not left it yet.
      std::int32_t next[4] = {-1, -1, -1, -1};
      forNeighbours(cur, [&](std::int32_t j, int dir) {
        const std::int32_t l = label[std::size_t(j)];
        if (l >= 0) {
          if (l == k)
            adj_k = true;
          else if (end < 0)
            end = l;
        } else if (l == kLine) {
          const int slot = (dir % 2) + (!left_start && touches(j, k) ? 2 : 0);
          if (next[slot] < 0) next[slot] = j;
        }
      });
      left_start |= !adj_k;
      if (end < 0 && adj_k && left_start) end = k;
      if (end >= 0) {
        e.b = end;
        break;
      }
      const std::int32_t* pick =
          std::find_if(next, next + 4, [](std::int32_t j) { return j >= 0; });
      const std::int32_t next_cell = pick < next + 4 ? *pick : -1;
      if (next_cell < 0) {  // dead end (the rest was traced already): make it a node
        tcells.pop_back();
        e.b = addLineNode(cur, GvdNodeKind::kEndpoint);
        break;
      }
      label[std::size_t(next_cell)] = kVisited;
      edge_of[std::size_t(next_cell)] = eid;
      tcells.push_back(next_cell);
      cur = next_cell;
    }
    e.end = std::uint32_t(tcells.size());
    edges.push_back(e);
    ++live_edges;
  }

  double step(std::int32_t p, std::int32_t q) const {
    const int W = w();
    const std::int32_t d = q > p ? q - p : p - q;
    if (d == 1 || d == W) return 1.0;
    if (d == W + 1 || d == W - 1) return 1.4142135623730951;
    const double dx = p % W - q % W, dy = p / W - q / W;
    return std::sqrt(dx * dx + dy * dy);
  }

  // Length, then the nodes sampled along the edge (split evenly, no piece longer than the spacing)
  // and the pieces between them, with their bottleneck clearance.
  void finishEdge(TopoEdge& e) {
    const std::span<const std::int32_t> ecells = cellsOf(e);
    const std::size_t m = ecells.size();
    cum.resize(m);
    std::int32_t prev = nodes[std::size_t(e.a)].rep;
    double acc = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      acc += step(prev, ecells[i]);
      cum[i] = acc;
      prev = ecells[i];
    }
    e.length = acc + step(prev, nodes[std::size_t(e.b)].rep);
    e.tiny = e.a == e.b && m < 6;
    e.samples_begin = e.samples_end = std::uint32_t(samples.size());
    e.pieces_begin = e.pieces_end = std::uint32_t(pieces.size());
    if (e.tiny) return;
    const double spacing_cells = std::max(1.0, options.node_spacing_m / geometry.resolution());
    int count = std::max(1, int(std::ceil(e.length / spacing_cells - 1e-9)));
    if (e.a == e.b) count = std::max(count, 3);
    count = std::min<int>(count, int(m) + 1);
    int from = kEndA;
    double from_len = 0.0;
    std::uint32_t cb = e.begin;  // the current piece's first cell in tcells
    int made = 1;
    // Bottleneck by the clearance key (squared distance when exact: no square roots per cell).
    double minkey = in->clearanceKey(std::size_t(nodes[std::size_t(e.a)].rep));
    double target = count > 1 ? e.length * made / count : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m; ++i) {
      const double key = in->clearanceKey(std::size_t(ecells[i]));
      minkey = std::min(minkey, key);
      if (cum[i] >= target) {
        const int sid = int(samples.size() - e.samples_begin);
        const std::uint32_t at = e.begin + std::uint32_t(i);
        samples.push_back({ecells[i], in->keyToCells(key)});
        pieces.push_back({from, sid, cum[i] - from_len, in->keyToCells(minkey), cb, at});
        from = sid;
        from_len = cum[i];
        minkey = key;
        cb = at + 1;
        ++made;
        target = made < count ? e.length * made / count : std::numeric_limits<double>::infinity();
      }
    }
    minkey = std::min(minkey, in->clearanceKey(std::size_t(nodes[std::size_t(e.b)].rep)));
    const bool degenerate = from == kEndA && e.a == e.b && cb == e.end;
    if (!degenerate)
      pieces.push_back({from, kEndB, e.length - from_len, in->keyToCells(minkey), cb, e.end});
    e.samples_end = std::uint32_t(samples.size());
    e.pieces_end = std::uint32_t(pieces.size());
  }

  // Clusters, traces and loop cuts for the dirty cells (sorted by index, labels reset to their
  // kind). The untouched clusters adjacent to dirty line cells launch again too, from their
  // original breadth-first positions, so that every launch keeps its key.
  void extract(const std::vector<std::int32_t>& cells) {
    const int first_node = int(nodes.size());
    const std::size_t first_edge = edges.size();
    for (std::int32_t c : cells)
      if (unclustered(label[std::size_t(c)])) cluster(c);
    involved.clear();
    for (int k = first_node; k < int(nodes.size()); ++k) involved.push_back(k);
    node_mark.resize(nodes.size(), 0);  // all zero between uses: cleared by clearMarks()
    for (std::int32_t c : cells) {
      if (first_node == 0) break;  // a full extraction: no clean cluster exists
      if (label[std::size_t(c)] != kLine) continue;
      forNeighbours(c, [&](std::int32_t j, int) {
        const std::int32_t l = label[std::size_t(j)];
        if (l >= 0 && l < first_node && !node_mark[std::size_t(l)]) {
          node_mark[std::size_t(l)] = 1;
          involved.push_back(l);
        }
      });
    }
    clearMarks(involved);
    if (involved.size() > std::size_t(int(nodes.size()) - first_node))
      std::sort(involved.begin(), involved.end(), [&](int p, int q) {
        return node_cells[nodes[std::size_t(p)].cells_begin] <
               node_cells[nodes[std::size_t(q)].cells_begin];
      });
    for (int k : involved) {
      // By value: trace() appends nodes, which may move the vector and leave a reference dangling.
      const std::uint32_t cells_begin = nodes[std::size_t(k)].cells_begin;
      const std::uint32_t cells_end = nodes[std::size_t(k)].cells_end;
      const std::int32_t seed = node_cells[cells_begin];
      for (std::uint32_t ci = cells_begin; ci < cells_end; ++ci) {
        const std::int32_t s = node_cells[ci];
        forNeighbours(s, [&](std::int32_t j, int dir) {
          if (label[std::size_t(j)] == kLine)
            trace(k, j, launchKey(0, seed, ci - cells_begin, dir));
        });
      }
    }
    // Closed loops without any node: cut them open at one cell.
    for (std::int32_t c : cells) {
      if (label[std::size_t(c)] != kLine) continue;
      const int k = addLineNode(c, GvdNodeKind::kSampled);
      forNeighbours(c, [&](std::int32_t j, int dir) {
        if (label[std::size_t(j)] == kLine) trace(k, j, launchKey(1, c, 0, dir));
      });
    }
    for (std::size_t e = first_edge; e < edges.size(); ++e) finishEdge(edges[e]);
  }

  // Every node's incidence list afresh, with room for two more edges each.
  void buildIncidence() {
    const std::size_t nn = nodes.size();
    inc_count.assign(nn, 0);
    degree.assign(nn, 0);
    for (const TopoEdge& e : edges) {
      if (!e.alive) continue;
      ++inc_count[std::size_t(e.a)];
      if (e.b != e.a) ++inc_count[std::size_t(e.b)];
      if (!e.tiny) {
        ++degree[std::size_t(e.a)];
        ++degree[std::size_t(e.b)];
      }
    }
    inc_begin.resize(nn);
    inc_cap.resize(nn);
    std::uint32_t at = 0;
    for (std::size_t v = 0; v < nn; ++v) {
      inc_begin[v] = at;
      inc_cap[v] = inc_count[v] + 2;
      at += inc_cap[v];
      inc_count[v] = 0;
    }
    inc.resize(at);
    inc_garbage = 0;
    for (std::size_t ei = 0; ei < edges.size(); ++ei) {
      const TopoEdge& e = edges[ei];
      if (!e.alive) continue;
      inc[inc_begin[std::size_t(e.a)] + inc_count[std::size_t(e.a)]++] = std::uint32_t(ei);
      if (e.b != e.a)
        inc[inc_begin[std::size_t(e.b)] + inc_count[std::size_t(e.b)]++] = std::uint32_t(ei);
    }
    // Incident edges in launch order (already so after a full extraction).
    for (std::size_t v = 0; v < nn; ++v) {
      std::uint32_t* b = inc.data() + inc_begin[v];
      std::uint32_t* e = b + inc_count[v];
      for (std::uint32_t* p = b + 1; p < e; ++p)
        for (std::uint32_t* q = p; q > b && edges[*(q - 1)].key > edges[*q].key; --q)
          std::swap(*(q - 1), *q);
    }
  }
  // update()'s incidence: the killed edges leave their ends' lists, the new nodes get empty
  // ones, the new edges join their ends' lists in launch order (a full list moves to the end of
  // the pool with twice the room; the pool is rebuilt once half of it is dead).
  void patchIncidence(std::size_t first_edge) {
    for (std::uint32_t ei : killed_edges) {
      const TopoEdge& e = edges[ei];
      for (int v : {e.a, e.b}) {
        if (v == e.b && e.b == e.a) break;
        std::uint32_t* list = inc.data() + inc_begin[std::size_t(v)];
        std::uint32_t* end = list + inc_count[std::size_t(v)];
        std::copy(std::find(list, end, ei) + 1, end, std::find(list, end, ei));
        --inc_count[std::size_t(v)];
      }
      if (!e.tiny) --degree[std::size_t(e.a)], --degree[std::size_t(e.b)];
    }
    inc_begin.resize(nodes.size(), 0);
    inc_count.resize(nodes.size(), 0);
    inc_cap.resize(nodes.size(), 0);
    degree.resize(nodes.size(), 0);
    for (std::size_t ei = first_edge; ei < edges.size(); ++ei) {
      const TopoEdge& e = edges[ei];
      link(e.a, std::uint32_t(ei));
      if (e.b != e.a) link(e.b, std::uint32_t(ei));
      if (!e.tiny) ++degree[std::size_t(e.a)], ++degree[std::size_t(e.b)];
    }
    if (inc_garbage > inc.size() / 2 + 4096) buildIncidence();
  }
  void link(int v, std::uint32_t ei) {
    const std::size_t k = std::size_t(v);
    if (inc_count[k] == inc_cap[k]) {
      const std::uint32_t from = inc_begin[k];
      inc_garbage += inc_cap[k];
      inc_begin[k] = std::uint32_t(inc.size());
      inc_cap[k] = std::max(4u, 2 * inc_cap[k]);
      inc.resize(inc.size() + inc_cap[k]);
      std::copy_n(inc.begin() + from, inc_count[k], inc.begin() + inc_begin[k]);
    }
    std::uint32_t* b = inc.data() + inc_begin[k];
    std::uint32_t* q = b + inc_count[k]++;
    *q = ei;
    for (; q > b && edges[*(q - 1)].key > edges[*q].key; --q) std::swap(*(q - 1), *q);
  }

  // Cells closer than the clearance are free by definition (unknown counts as obstacle), so only
  // the annulus between clearance - 0.5 and clearance + margin is searched.
  bool nearUnknown(const TopoNode& node) const {
    if (!in->unknown) return false;
    const int W = w(), H = h();
    const double R = node.clearance + options.unknown_margin_cells;
    const double rin = std::max(0.0, node.clearance - 0.5);
    const int ri = int(std::ceil(R));
    const int x = node.rep % W, y = node.rep / W;
    auto check = [&](int yy, int xa, int xb) {
      for (int xx = std::max(xa, 0); xx <= std::min(xb, W - 1); ++xx)
        if (in->unknown[std::size_t(yy) * std::size_t(W) + std::size_t(xx)]) return true;
      return false;
    };
    for (int dy = -ri; dy <= ri; ++dy) {
      const int yy = y + dy;
      if (yy < 0 || yy >= H) continue;
      const double o2 = R * R - double(dy) * dy;
      if (o2 < 0) continue;
      const int dxo = int(std::floor(std::sqrt(o2)));
      const double i2 = rin * rin - double(dy) * dy;
      const int dxi = i2 > 0 ? int(std::ceil(std::sqrt(i2))) - 1 : -1;
      if (check(yy, x - dxo, x - dxi - 1) || check(yy, x + dxi + 1, x + dxo)) return true;
    }
    return false;
  }

  // Step 2 of update(): the dirty closure of the cells whose kind or clearance changed, into
  // `dirty` (killing the nodes and edges they held).
  void closeDirty(const CellBox& kinds, const CellBox& clearance) {
    const auto rowOf = [&](int y) { return std::size_t(y) * std::size_t(w()); };
    // 2. Dirty closure: seeds are the old and new graph cells where the kinds or clearances
    // changed. Old graph cells are the cells of the last input's diagram (labels of the others are
    // kNone), and the diagram changed only inside `kinds`: elsewhere the new diagram cells are the
    // old ones. (The order of the seeds does not matter: the closure is a set, and extraction sorts
    // it.)
    CellBox seeds = kinds;
    seeds.unite(clearance);
    work.clear();
    dirty.clear();
    bases.clear();
    killed_nodes.clear();
    killed_edges.clear();
    for (int y = seeds.y0; y < seeds.y1; ++y)
      forEachSet(in->gvd, rowOf(y) + std::size_t(seeds.x0), rowOf(y) + std::size_t(seeds.x1),
                 [&](std::size_t i) { push(std::int32_t(i)); });
    // Cells that left the diagram: 8 labels at a time into a bit mask (no branch per cell).
    for (int y = kinds.y0; y < kinds.y1; ++y) {
      const std::size_t end = rowOf(y) + std::size_t(kinds.x1);
      std::size_t i = rowOf(y) + std::size_t(kinds.x0);
      const std::int32_t* labels = label.data();
      for (; i + 8 <= end; i += 8) {
        unsigned m = 0;
        for (int k = 0; k < 8; ++k) m |= unsigned(labels[i + std::size_t(k)] != kNone) << k;
        for (; m; m &= m - 1) push(std::int32_t(i + std::size_t(__builtin_ctz(m))));
      }
      for (; i < end; ++i)
        if (labels[i] != kNone) push(std::int32_t(i));
    }
    while (!work.empty()) {
      const std::int32_t c = work.back();
      work.pop_back();
      const std::int32_t l = label[std::size_t(c)];
      if (l >= 0)
        killNode(l);
      else if (l == kVisited)
        killEdge(edge_of[std::size_t(c)]);
      const std::uint8_t k = in->gvd[c] ? kind[std::size_t(c)] : std::uint8_t(kNotGvd);
      if (k == kKindLine) {
        // The whole line component.
        forNeighbours(c, [&](std::int32_t j, int) {
          if (kind[std::size_t(j)] == kKindLine) push(j);
        });
      } else if (k != kNotGvd) {
        // The whole cluster and the line components it launches into.
        forNeighbours(c, [&](std::int32_t j, int) { push(j); });
      }
    }
  }

  // Step 4 of update(): the bases whose spurs may have changed, each once.
  void collectPruneBases(int first_node, std::size_t first_edge, const CellBox& unknown) {
    // 4. Spur pruning again at the bases whose spurs may have changed: ends of new or removed
    // edges, end points near changed unknown cells, and every node one edge from those.
    for (int v = first_node; v < int(nodes.size()); ++v) bases.push_back(v);
    for (std::size_t e = first_edge; e < edges.size(); ++e) {
      bases.push_back(edges[e].a);
      bases.push_back(edges[e].b);
    }
    if (!unknown.empty() && in->unknown) {
      for (std::size_t v = 0; v < nodes.size(); ++v) {
        // The degrees first: a small array, where most nodes are ruled out without loading
        // their records (this loop runs over every node at each update).
        if (degree[v] != 1) continue;
        const TopoNode& node = nodes[v];
        if (!node.alive) continue;
        const int x = node.rep % w(), y = node.rep / w();
        const int dx = std::max({unknown.x0 - x, 0, x - (unknown.x1 - 1)});
        const int dy = std::max({unknown.y0 - y, 0, y - (unknown.y1 - 1)});
        const double reach = node.clearance + options.unknown_margin_cells + 1.0;
        if (double(dx) * dx + double(dy) * dy <= reach * reach) bases.push_back(int(v));
      }
    }
    node_mark.resize(nodes.size(), 0);
    std::size_t direct = bases.size();
    for (std::size_t i = 0; i < direct; ++i) {
      const int v = bases[i];
      if (!nodes[std::size_t(v)].alive) continue;
      for (std::uint32_t ei : incident(v)) {
        const TopoEdge& e = edges[ei];
        bases.push_back(e.a == v ? e.b : e.a);
      }
    }
    std::size_t keep = 0;
    for (int v : bases) {
      if (!nodes[std::size_t(v)].alive || node_mark[std::size_t(v)]) continue;
      node_mark[std::size_t(v)] = 1;
      bases[keep++] = v;
    }
    bases.resize(keep);
  }

  // What patchOutput() must look at after update(): the nodes whose wantNode may have changed
  // (new, killed, re-pruned bases, ends of new, killed or re-pruned edges) and the edges whose
  // wantEdge may have changed (new, killed, and every live edge at one of those nodes: its
  // pruning, its ends and its short-edge group are all there).
  void collectOutputChecks(int first_node, std::size_t first_edge) {
    check_nodes.clear();
    check_edges.clear();
    check_mark.resize(nodes.size(), 0);
    edge_mark.resize(edges.size(), 0);
    auto node = [&](int v) {
      if (check_mark[std::size_t(v)]) return;
      check_mark[std::size_t(v)] = 1;
      check_nodes.push_back(v);
    };
    auto edge = [&](std::uint32_t ei) {
      if (edge_mark[ei]) return;
      edge_mark[ei] = 1;
      check_edges.push_back(ei);
    };
    for (int v : killed_nodes) node(v);
    for (int v = first_node; v < int(nodes.size()); ++v) node(v);
    for (std::uint32_t ei : killed_edges) node(edges[ei].a), node(edges[ei].b), edge(ei);
    for (std::uint32_t ei = std::uint32_t(first_edge); ei < edges.size(); ++ei)
      node(edges[ei].a), node(edges[ei].b), edge(ei);
    for (int b : bases) {
      node(b);
      for (std::uint32_t ei : incident(b)) node(edges[ei].a), node(edges[ei].b);
    }
    for (int v : check_nodes)
      for (std::uint32_t ei : incident(v)) edge(ei);
    for (int v : check_nodes) check_mark[std::size_t(v)] = 0;
    for (std::uint32_t ei : check_edges) edge_mark[ei] = 0;
  }

  // Spur pruning, never a branch that ends near unknown space. A spur (end point of degree 1 to a
  // base of degree >= 3) is pruned when no longer than spur_factor * the base's radius; decisions
  // at one base interact only through its degree, so each base is pruned on its own, its spurs in
  // launch order (the order a full extraction meets them). node_mark flags `base_nodes`; a spur
  // whose base is not among them keeps its decision (nothing it depends on changed).
  int baseOf(const TopoEdge& e) const {
    if (e.tiny || e.a == e.b) return -1;
    const int da = degree[std::size_t(e.a)], db = degree[std::size_t(e.b)];
    if (da == 1 && db >= 3) return e.b;
    if (db == 1 && da >= 3) return e.a;
    return -1;
  }
  void prune(const std::vector<int>& base_nodes) {
    for (int b : base_nodes)
      for (std::uint32_t ei : incident(b)) {
        TopoEdge& e = edges[ei];
        const int base = baseOf(e);
        if (base < 0 || node_mark[std::size_t(base)]) e.pruned = false;
      }
    if (options.spur_factor <= 0.0) return;
    for (int b : base_nodes) {
      int deg = degree[std::size_t(b)];
      if (deg < 3) continue;
      const double max_len = options.spur_factor * nodes[std::size_t(b)].clearance;
      for (std::uint32_t ei : incident(b)) {
        if (deg < 3) break;
        TopoEdge& e = edges[ei];
        if (baseOf(e) != b || e.length > max_len) continue;
        if (nearUnknown(nodes[std::size_t(e.a == b ? e.b : e.a)])) continue;
        e.pruned = true;
        --deg;
      }
    }
  }

  // ---- The output graph, patched: each live topology node and kept edge is in it exactly when
  // it should be (wantNode, wantEdge), with back-pointers from the output to its owner. ----

  // A pruned spur takes its end point (degree 1) with it.
  bool wantNode(int v) const {
    const TopoNode& node = nodes[std::size_t(v)];
    if (!node.alive) return false;
    if (degree[std::size_t(v)] != 1) return true;
    for (std::uint32_t ei : incident(v))
      if (edges[ei].pruned) return false;
    return true;
  }
  bool keptEdge(const TopoEdge& e) const {
    return e.alive && !e.tiny && !e.pruned && wantNode(e.a) && wantNode(e.b);
  }
  static bool shortEdge(const TopoEdge& e) { return e.length < 2.5 && e.a != e.b; }
  // Parallel short edges between the same two nodes are artefacts: only the first launched stays.
  bool wantEdge(std::uint32_t ei) const {
    const TopoEdge& e = edges[ei];
    if (!keptEdge(e)) return false;
    if (!shortEdge(e)) return true;
    for (std::uint32_t fi : incident(e.a)) {
      const TopoEdge& f = edges[fi];
      if (fi != ei && shortEdge(f) && nodePair(f) == nodePair(e) && f.key < e.key && keptEdge(f))
        return false;
    }
    return true;
  }

  int addOutNode(GvdGraph& g, std::int32_t cell, double clearance_cells, GvdNodeKind k,
                 std::int64_t owner) {
    GvdNode node;
    node.cell = geometry.cellAt(std::size_t(cell));
    node.position = geometry.centerOf(node.cell);
    node.radius_m = clearance_cells * geometry.resolution();
    node.kind = k;
    const int id = int(g.nodes_.size());
    g.nodes_.push_back(node);
    g.adj_begin_.push_back(std::uint32_t(g.adj_.size()));
    g.adj_count_.push_back(0);
    g.adj_cap_.push_back(4);
    g.adj_.resize(g.adj_.size() + 4);
    g.node_at_[std::size_t(cell)] = id;
    g.written_.push_back(id);
    out_node_owner.push_back(owner);
    return id;
  }
  void setOwnerOut(std::int64_t owner, int id) {
    if (owner >= 0)
      node_out[std::size_t(owner)] = id;
    else
      sample_out[std::size_t(-owner - 1)] = id;
  }
  // Removes output node f (no edge left at it): the last node takes its id.
  void removeOutNode(GvdGraph& g, int f) {
    const std::size_t fi = std::size_t(f), last = g.nodes_.size() - 1;
    g.node_at_[geometry.index(g.nodes_[fi].cell)] = -1;
    g.garbage_adj_ += g.adj_cap_[fi];
    if (fi != last) {
      g.nodes_[fi] = g.nodes_[last];
      g.adj_begin_[fi] = g.adj_begin_[last];
      g.adj_count_[fi] = g.adj_count_[last];
      g.adj_cap_[fi] = g.adj_cap_[last];
      g.node_at_[geometry.index(g.nodes_[fi].cell)] = f;
      g.written_.push_back(f);
      for (std::uint32_t ei : g.incident(f)) {
        GvdEdge& e = g.edges_[ei];
        if (e.a == int(last)) e.a = f;
        if (e.b == int(last)) e.b = f;
      }
      out_node_owner[fi] = out_node_owner[last];
      setOwnerOut(out_node_owner[fi], f);
    }
    g.nodes_.pop_back();
    g.adj_begin_.pop_back();
    g.adj_count_.pop_back();
    g.adj_cap_.pop_back();
    out_node_owner.pop_back();
  }
  void linkOut(GvdGraph& g, int v, std::uint32_t ei) {
    const std::size_t k = std::size_t(v);
    if (g.adj_count_[k] == g.adj_cap_[k]) {  // full: move the list to the end, twice the room
      const std::uint32_t from = g.adj_begin_[k];
      g.garbage_adj_ += g.adj_cap_[k];
      g.adj_begin_[k] = std::uint32_t(g.adj_.size());
      g.adj_cap_[k] = std::uint16_t(2 * g.adj_cap_[k]);
      g.adj_.resize(g.adj_.size() + g.adj_cap_[k]);
      std::copy_n(g.adj_.begin() + from, g.adj_count_[k], g.adj_.begin() + g.adj_begin_[k]);
    }
    g.adj_[g.adj_begin_[k] + g.adj_count_[k]++] = ei;
  }
  void unlinkOut(GvdGraph& g, int v, std::uint32_t ei) {
    const std::size_t k = std::size_t(v);
    std::uint32_t* list = g.adj_.data() + g.adj_begin_[k];
    const std::uint32_t n = g.adj_count_[k];
    std::uint32_t* at = std::find(list, list + n, ei);
    std::copy(at + 1, list + n, at);  // keep the order: incident edges stay in launch order
    --g.adj_count_[k];
  }
  void relinkOut(GvdGraph& g, int v, std::uint32_t from, std::uint32_t to) {
    std::uint32_t* list = g.adj_.data() + g.adj_begin_[std::size_t(v)];
    *std::find(list, list + g.adj_count_[std::size_t(v)], from) = to;
  }
  std::uint32_t addOutEdge(GvdGraph& g, int a, int b, const Piece& p, std::uint32_t piece) {
    GvdEdge out;
    out.a = a;
    out.b = b;
    out.length_m = p.length * geometry.resolution();
    out.min_clearance_m = p.min_clearance * geometry.resolution();
    out.cells_begin = std::uint32_t(g.edge_cells_.size());
    g.edge_cells_.insert(g.edge_cells_.end(), tcells.begin() + p.cells_begin,
                         tcells.begin() + p.cells_end);
    out.cells_end = std::uint32_t(g.edge_cells_.size());
    const std::uint32_t id = std::uint32_t(g.edges_.size());
    g.edges_.push_back(out);
    linkOut(g, a, id);
    if (b != a) linkOut(g, b, id);
    out_edge_owner.push_back(piece);
    return id;
  }
  // Removes output edge ei: the last edge takes its id.
  void removeOutEdge(GvdGraph& g, std::uint32_t ei) {
    const GvdEdge e = g.edges_[ei];
    unlinkOut(g, e.a, ei);
    if (e.b != e.a) unlinkOut(g, e.b, ei);
    g.garbage_cells_ += e.cells_end - e.cells_begin;
    const std::uint32_t last = std::uint32_t(g.edges_.size() - 1);
    if (ei != last) {
      const GvdEdge& moved = g.edges_[last];
      relinkOut(g, moved.a, last, ei);
      if (moved.b != moved.a) relinkOut(g, moved.b, last, ei);
      g.edges_[ei] = moved;
      out_edge_owner[ei] = out_edge_owner[last];
      piece_out[out_edge_owner[ei]] = ei;
    }
    g.edges_.pop_back();
    out_edge_owner.pop_back();
  }

  void emitNode(GvdGraph& g, int v) {
    const TopoNode& node = nodes[std::size_t(v)];
    node_out[std::size_t(v)] = addOutNode(g, node.rep, node.clearance, node.kind, v);
  }
  void unemitNode(GvdGraph& g, int v) {
    removeOutNode(g, node_out[std::size_t(v)]);
    node_out[std::size_t(v)] = -1;
  }
  // An edge's sampled nodes, then its pieces between them.
  void emitEdge(GvdGraph& g, std::uint32_t ei) {
    TopoEdge& e = edges[ei];
    for (std::uint32_t si = e.samples_begin; si < e.samples_end; ++si)
      sample_out[si] = addOutNode(g, samples[si].cell, samples[si].clearance, GvdNodeKind::kSampled,
                                  -std::int64_t(si) - 1);
    auto id = [&](int local) {
      return local == kEndA   ? node_out[std::size_t(e.a)]
             : local == kEndB ? node_out[std::size_t(e.b)]
                              : sample_out[e.samples_begin + std::uint32_t(local)];
    };
    for (std::uint32_t pi = e.pieces_begin; pi < e.pieces_end; ++pi)
      piece_out[pi] = addOutEdge(g, id(pieces[pi].from), id(pieces[pi].to), pieces[pi], pi);
    e.emitted = true;
  }
  void unemitEdge(GvdGraph& g, std::uint32_t ei) {
    TopoEdge& e = edges[ei];
    for (std::uint32_t pi = e.pieces_begin; pi < e.pieces_end; ++pi)
      removeOutEdge(g, piece_out[pi]);
    for (std::uint32_t si = e.samples_begin; si < e.samples_end; ++si) {
      removeOutNode(g, sample_out[si]);
      sample_out[si] = -1;
    }
    e.emitted = false;
  }

  // Brings the output in line with the topology for the nodes `check_nodes` and the edges
  // `check_edges` (together: everything whose wantNode / wantEdge may have changed): removals
  // first (edges, then the nodes they leave bare), then additions (nodes, then edges).
  void patchOutput(GvdGraph& g) {
    node_out.resize(nodes.size(), -1);
    sample_out.resize(samples.size(), -1);
    piece_out.resize(pieces.size(), 0);
    for (std::uint32_t ei : check_edges)
      if (edges[ei].emitted && !wantEdge(ei)) unemitEdge(g, ei);
    for (int v : check_nodes)
      if (node_out[std::size_t(v)] >= 0 && !wantNode(v)) unemitNode(g, v);
    for (int v : check_nodes)
      if (node_out[std::size_t(v)] < 0 && wantNode(v)) emitNode(g, v);
    for (std::uint32_t ei : check_edges)
      if (!edges[ei].emitted && wantEdge(ei)) emitEdge(g, ei);
    compactOutput(g);
    if (g.written_.size() > 2 * g.nodes_.size() + 4096) g.newGeneration();
    g.components_ = -1;
    g.stamp_ = ++stamp;
  }

  // The two pools keep dead ranges of removed edges and moved incidence lists: copy the live ones
  // into fresh pools once the dead outnumber them (amortized O(1) per change).
  void compactOutput(GvdGraph& g) {
    if (g.garbage_cells_ > g.edge_cells_.size() / 2 + 4096) {
      out_cells.clear();
      for (GvdEdge& e : g.edges_) {
        const std::uint32_t begin = std::uint32_t(out_cells.size());
        out_cells.insert(out_cells.end(), g.edge_cells_.begin() + e.cells_begin,
                         g.edge_cells_.begin() + e.cells_end);
        e.cells_begin = begin;
        e.cells_end = std::uint32_t(out_cells.size());
      }
      g.edge_cells_.swap(out_cells);
      g.garbage_cells_ = 0;
    }
    if (g.garbage_adj_ > g.adj_.size() / 2 + 4096) {
      out_adj.clear();
      for (std::size_t v = 0; v < g.nodes_.size(); ++v) {
        const std::uint32_t begin = std::uint32_t(out_adj.size());
        out_adj.insert(out_adj.end(), g.adj_.begin() + g.adj_begin_[v],
                       g.adj_.begin() + g.adj_begin_[v] + g.adj_cap_[v]);
        g.adj_begin_[v] = begin;
      }
      g.adj_.swap(out_adj);
      g.garbage_adj_ = 0;
    }
  }

  // The two end nodes of an edge as one key, the lower first.
  static std::uint64_t nodePair(const TopoEdge& e) {
    return (std::uint64_t(std::uint32_t(std::min(e.a, e.b))) << 32) |
           std::uint32_t(std::max(e.a, e.b));
  }

  // Drops the dead topology from the pools, renumbering the live nodes and edges in their order
  // (keys, labels and the output graph stay what they are; only ids and owner pointers move).
  // The fresh pools are kept scratch (`spare`): no allocation once they have grown.
  void compactTopology() {
    compactNodes();
    compactEdges();
    node_mark.assign(nodes.size(), 0);
  }
  void compactNodes() {
    Spare& c = spare;
    c.new_id.assign(nodes.size(), -1);
    c.nodes.clear();
    c.node_cells.clear();
    c.node_out.clear();
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      if (!nodes[v].alive) continue;
      TopoNode node = nodes[v];
      const int id = int(c.nodes.size());
      c.new_id[v] = id;
      node.cells_begin = std::uint32_t(c.node_cells.size());
      for (std::int32_t cell : cellsOf(nodes[v])) {
        c.node_cells.push_back(cell);
        label[std::size_t(cell)] = id;
      }
      node.cells_end = std::uint32_t(c.node_cells.size());
      if (node_out[v] >= 0) out_node_owner[std::size_t(node_out[v])] = id;
      c.node_out.push_back(node_out[v]);
      c.nodes.push_back(node);
    }
    nodes.swap(c.nodes);
    node_cells.swap(c.node_cells);
    node_out.swap(c.node_out);
  }
  void compactEdges() {
    Spare& c = spare;
    c.edges.clear();
    c.tcells.clear();
    c.samples.clear();
    c.pieces.clear();
    c.sample_out.clear();
    c.piece_out.clear();
    for (const TopoEdge& old : edges) {
      if (!old.alive) continue;
      TopoEdge e = old;
      const std::int32_t eid = std::int32_t(c.edges.size());
      e.a = c.new_id[std::size_t(old.a)];
      e.b = c.new_id[std::size_t(old.b)];
      e.begin = std::uint32_t(c.tcells.size());
      for (std::int32_t cell : cellsOf(old)) {
        c.tcells.push_back(cell);
        edge_of[std::size_t(cell)] = eid;
      }
      e.end = std::uint32_t(c.tcells.size());
      e.samples_begin = std::uint32_t(c.samples.size());
      for (std::uint32_t si = old.samples_begin; si < old.samples_end; ++si) {
        const int f = old.emitted ? sample_out[si] : -1;
        if (f >= 0) out_node_owner[std::size_t(f)] = -std::int64_t(c.samples.size()) - 1;
        c.sample_out.push_back(f);
        c.samples.push_back(samples[si]);
      }
      e.samples_end = std::uint32_t(c.samples.size());
      e.pieces_begin = std::uint32_t(c.pieces.size());
      for (std::uint32_t pi = old.pieces_begin; pi < old.pieces_end; ++pi) {
        Piece p = pieces[pi];
        p.cells_begin = p.cells_begin - old.begin + e.begin;
        p.cells_end = p.cells_end - old.begin + e.begin;
        if (old.emitted) out_edge_owner[piece_out[pi]] = std::uint32_t(c.pieces.size());
        c.piece_out.push_back(piece_out[pi]);
        c.pieces.push_back(p);
      }
      e.pieces_end = std::uint32_t(c.pieces.size());
      c.edges.push_back(e);
    }
    edges.swap(c.edges);
    tcells.swap(c.tcells);
    samples.swap(c.samples);
    pieces.swap(c.pieces);
    sample_out.swap(c.sample_out);
    piece_out.swap(c.piece_out);
  }

  void clearMarks(const std::vector<int>& marked) {
    for (int v : marked) node_mark[std::size_t(v)] = 0;
  }

  // Invalidation closure of update(): cells pushed here are re-extracted.
  void push(std::int32_t c) {
    if (mark[std::size_t(c)]) return;
    mark[std::size_t(c)] = 1;
    work.push_back(c);
    dirty.push_back(c);
  }
  void killEdge(std::int32_t ei) {
    TopoEdge& e = edges[std::size_t(ei)];
    if (!e.alive) return;
    e.alive = false;
    --live_edges;
    killed_edges.push_back(std::uint32_t(ei));
    for (std::int32_t c : cellsOf(e)) push(c);
    for (int v : {e.a, e.b}) {
      if (!nodes[std::size_t(v)].cluster)
        killNode(v);  // a line cell made a node: part of the same line component
      else
        bases.push_back(v);  // a clean cluster that lost an edge: its spurs are pruned again
    }
  }
  void killNode(int v) {
    TopoNode& node = nodes[std::size_t(v)];
    if (!node.alive) return;
    node.alive = false;
    --live_nodes;
    killed_nodes.push_back(v);
    for (std::int32_t c : cellsOf(node)) push(c);
    if (std::size_t(v) < inc_begin.size())
      for (std::uint32_t ei : incident(v)) killEdge(std::int32_t(ei));
  }
};

GvdGraphBuilder::GvdGraphBuilder() : s_(std::make_unique<State>()) {}
GvdGraphBuilder::~GvdGraphBuilder() = default;
GvdGraphBuilder::GvdGraphBuilder(GvdGraphBuilder&&) noexcept = default;
GvdGraphBuilder& GvdGraphBuilder::operator=(GvdGraphBuilder&&) noexcept = default;

int GvdGraph::componentCount() const {
  if (components_ >= 0) return components_;
  std::vector<int> parent(nodes_.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const GvdEdge& e : edges_) {
    const int ra = findRoot(parent, e.a), rb = findRoot(parent, e.b);
    if (ra != rb) parent[std::size_t(ra)] = rb;
  }
  std::vector<int> comp_of_root(nodes_.size(), -1);
  component_.resize(nodes_.size());
  int comps = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int r = findRoot(parent, int(i));
    if (comp_of_root[std::size_t(r)] < 0) comp_of_root[std::size_t(r)] = comps++;
    component_[i] = comp_of_root[std::size_t(r)];
  }
  components_ = comps;
  return comps;
}

int GvdGraph::componentOf(int i) const {
  componentCount();
  return component_[std::size_t(i)];
}

std::vector<int> GvdGraph::nodesIn(const CellBox& box) const {
  std::vector<int> out;
  // A box smaller than the graph (the explorer's window on a large map) is read cell by cell in
  // the node lookup, its nodes then put in id order; a larger one by a pass over the nodes.
  const int height = lookup_width_ > 0 ? int(node_at_.size() / std::size_t(lookup_width_)) : 0;
  const CellBox b{std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, lookup_width_),
                  std::min(box.y1, height)};
  if (b.empty()) return out;  // every node's cell lies in the lookup
  if (b.area() >= nodes_.size()) {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (box.contains(nodes_[i].cell)) out.push_back(int(i));
    return out;
  }
  for (int y = b.y0; y < b.y1; ++y) {
    const std::int32_t* row = node_at_.data() + std::size_t(y) * std::size_t(lookup_width_);
    for (int x = b.x0; x < b.x1; ++x)
      if (row[x] >= 0) out.push_back(row[x]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

GvdGraph GvdGraphBuilder::build(const GvdGraphInput& in, const GvdGraphOptions& options,
                                GvdGraph recycle) {
  GvdGraph graph = std::move(recycle);
  graph.clear();
  if (!s_) s_ = std::make_unique<State>();
  State& s = *s_;
  stats_ = {};
  stats_.full = true;
  const std::size_t n = in.geometry.cellCount();
  graph.stamp_ = 0;
  if (n == 0 || !in.gvd) {
    s.valid = false;
    return graph;
  }
  if (graph.node_at_.size() != n || graph.lookup_width_ != in.geometry.width()) {
    graph.node_at_.assign(n, -1);
    graph.lookup_width_ = in.geometry.width();
    graph.reserve(n);
  }
  s.in = &in;
  if (!s.valid || !(s.geometry == in.geometry) || s.label.size() != n) {
    s.reset(in, options);
  } else {
    // The old graph's cells leave it (cheaper than clearing the whole map; dead topology's cells
    // are cleared too, harmlessly). `kind` is read only where the diagram is: never cleared.
    for (std::int32_t c : s.node_cells) s.label[std::size_t(c)] = kNone;
    for (std::int32_t c : s.tcells) s.label[std::size_t(c)] = kNone;
    s.options = options;
    s.clearTopology();
  }

  // The diagram cells (word-at-a-time scan: the diagram is sparse), labelled by crossing number.
  std::vector<std::int32_t>& cells = s.dirty;
  cells.clear();
  const std::uint8_t* gvd = in.gvd;
  forEachSet(gvd, 0, n, [&](std::size_t i) { cells.push_back(std::int32_t(i)); });
  for (std::int32_t c : cells) {
    const std::uint8_t k = s.kindOf(c);
    s.kind[std::size_t(c)] = k;
    s.label[std::size_t(c)] = labelOfKind(k);
  }
  stats_.cells_retraced = cells.size();
  s.extract(cells);
  s.buildIncidence();
  s.bases.clear();
  s.node_mark.assign(s.nodes.size(), 0);
  for (std::size_t v = 0; v < s.nodes.size(); ++v)
    if (s.degree[v] >= 3) {
      s.bases.push_back(int(v));
      s.node_mark[v] = 1;
    }
  s.prune(s.bases);
  s.clearMarks(s.bases);
  stats_.bases_repruned = s.bases.size();
  s.check_nodes.resize(s.nodes.size());
  std::iota(s.check_nodes.begin(), s.check_nodes.end(), 0);
  s.check_edges.resize(s.edges.size());
  std::iota(s.check_edges.begin(), s.check_edges.end(), 0u);
  s.patchOutput(graph);
  s.in = nullptr;
  return graph;
}

GvdGraph GvdGraphBuilder::update(const GvdGraphInput& in, const GvdGraphOptions& options,
                                 const GvdGraphChange& change, GvdGraph recycle) {
  if (!s_ || !s_->valid || !(s_->geometry == in.geometry) || !in.gvd ||
      options.node_spacing_m != s_->options.node_spacing_m ||
      options.spur_factor != s_->options.spur_factor ||
      options.unknown_margin_cells != s_->options.unknown_margin_cells ||
      // Only the last output can be patched.
      recycle.stamp_ != s_->stamp || recycle.stamp_ == 0)
    return build(in, options, std::move(recycle));
  State& s = *s_;
  GvdGraph graph = std::move(recycle);
  stats_ = {};
  s.in = &in;
  // Dead topology accumulates in the pools: drop it now and then (O(live topology)).
  if (s.nodes.size() > 3 * s.live_nodes + 64 || s.edges.size() > 3 * s.live_edges + 64) {
    s.compactTopology();
    s.buildIncidence();
    stats_.compacted = true;
  }
  const int w = s.w();
  auto rowOf = [&](int y) { return std::size_t(y) * std::size_t(w); };
  // 1. Crossing numbers change only next to cells whose membership changed (`kind` is read only
  // on diagram cells: the others keep stale kinds).
  const CellBox kinds = change.diagram.grown(1).clippedTo(s.geometry);
  for (int y = kinds.y0; y < kinds.y1; ++y)
    forEachSet(in.gvd, rowOf(y) + std::size_t(kinds.x0), rowOf(y) + std::size_t(kinds.x1),
               [&](std::size_t i) { s.kind[i] = s.kindOf(std::int32_t(i)); });
  // 2. Dirty closure: seeds are the old and new graph cells where the kinds or clearances changed.
  s.closeDirty(kinds, change.clearance.clippedTo(s.geometry));
  // 3. Re-extract the dirty cells, in index order, as a full extraction would meet them.
  std::sort(s.dirty.begin(), s.dirty.end());
  for (std::int32_t c : s.dirty) {
    s.mark[std::size_t(c)] = 0;
    s.label[std::size_t(c)] = in.gvd[c] ? labelOfKind(s.kind[std::size_t(c)]) : kNone;
  }
  const int first_node = int(s.nodes.size());
  const std::size_t first_edge = s.edges.size();
  s.extract(s.dirty);
  stats_.cells_retraced = s.dirty.size();
  s.patchIncidence(first_edge);
  // 4. Spur pruning again at the bases whose spurs may have changed.
  s.collectPruneBases(first_node, first_edge, change.unknown.clippedTo(s.geometry));
  s.prune(s.bases);
  s.clearMarks(s.bases);
  stats_.bases_repruned = s.bases.size();
  s.collectOutputChecks(first_node, first_edge);
  s.patchOutput(graph);
  s.in = nullptr;
  return graph;
}

int diagramComponents(const GridGeometry& geometry, const std::vector<std::uint8_t>& mask) {
  std::vector<std::uint8_t> seen(mask.size(), 0);
  int components = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i] || seen[i]) continue;
    ++components;
    floodCells(
        geometry, {geometry.cellAt(i)}, seen, std::uint8_t(1),
        [&](Cell, Cell n) { return mask[geometry.index(n)] != 0; }, [](Cell) { return true; });
  }
  return components;
}

}  // namespace gvdx
