// Exact shortest paths among circles: lazy A* on the tangent graph.
//
// A node is the arrival point of one directed tangent: the tangent from `from` (the start,
// or circle i left with orientation s_i) to `to` (circle j reached with orientation s_j,
// or the goal). Between circles there is exactly one such tangent for each (i, s_i, j, s_j),
// so the node is named by that key. Moving from a node P on circle i to a node K that
// leaves circle i costs the arc on circle i (in P's orientation) from P's arrival point
// to K's departure point, plus K's segment.
//
// Laziness: a node's tangent is computed when a neighbour is first expanded, and its
// segment's collision check (against every other circle) only when it is popped. The
// segment is the same whatever the parent, so a blocked one rules the node out for good,
// and keeping only the best cost pushed per node stays exact. The arc, which depends on
// the parent, is checked (against the parts of circle i inside overlapping circles) before
// the edge is pushed. With the Euclidean heuristic (consistent) the first goal pop is the
// shortest path.
//
// Successors are generated lazily too. Expanding a node on circle i does not compute its
// 4n tangents at once: it pushes one generator entry that walks the other circles j in
// increasing order of a lower bound of any edge's f through j,
//   g + max(0, |c_i c_j| - r_i - r_j) + max(0, |c_j G| - r_j)   (gap, then heuristic),
// computing the tangents to j only when the generator is popped at that bound. Circles far
// from the shortest path are never touched.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "nav_tangent/planner.h"

namespace nav_tangent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  int from = -1;  ///< circle left (-1: the start)
  int from_s = 0;
  int to = 0;  ///< circle reached (n: the goal)
  int to_s = 0;
  bool exists = false;                               ///< the tangent exists at all
  int8_t segment_ok = -1;                            ///< -1 not checked yet, 0 blocked, 1 clear
  Eigen::Vector2d depart = Eigen::Vector2d::Zero();  ///< on circle `from` (or the start)
  Eigen::Vector2d arrive = Eigen::Vector2d::Zero();  ///< on circle `to` (or the goal)
  double depart_rad = 0.0;                           ///< angle of `depart` on circle `from`
  double arrive_rad = 0.0;                           ///< angle of `arrive` on circle `to`
  double length = 0.0;
  double best_g = kInf;  ///< best cost pushed so far
  bool closed = false;
  int parent = -1;  ///< node whose arrival circle this node departs from
};

struct Entry {
  double f;
  double g;
  int node;    ///< node to close, or -1 for a successor generator of `parent`
  int parent;  ///< node expanded (-1: the start)
  int next;    ///< generators: position in the parent circle's candidate order
  bool operator>(const Entry& o) const { return f > o.f; }
};

/// A circle to try from some circle, with the distance part of the f lower bound.
struct Candidate {
  double bound;
  int circle;
  bool operator<(const Candidate& o) const { return bound < o.bound; }
};

/// The search's containers. One per thread, reused from plan to plan: the buffers keep
/// their capacity, so a replanning robot does not allocate (and page-fault) per plan.
struct Workspace {
  std::vector<Node> nodes;
  std::vector<std::vector<int>> node_of_key;  ///< see TangentGraphSearch::slotOf()
  std::vector<std::vector<AngularInterval>> blocked;
  std::vector<char> blocked_ready;
  std::vector<std::vector<Candidate>> order;  ///< per circle, the start at index n
  std::vector<double> to_goal;                ///< max(0, |c_j G| - r_j)
  std::vector<Entry> open;                    ///< binary min-heap on f

  void reset(size_t n) {
    nodes.clear();
    resetRows(node_of_key, 2 * (n + 1));
    resetRows(blocked, n);
    blocked_ready.assign(n, 0);
    resetRows(order, n + 1);
    to_goal.clear();
    open.clear();
  }

  template <typename T>
  static void resetRows(std::vector<std::vector<T>>& rows, size_t n) {
    if (rows.size() < n) rows.resize(n);
    for (size_t i = 0; i < n; ++i) rows[i].clear();
  }
};

Workspace& threadWorkspace() {
  thread_local Workspace workspace;
  return workspace;
}

class TangentGraphSearch {
 public:
  TangentGraphSearch(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m)
      : start_(start),
        goal_(goal),
        circles_(circles),
        n_(static_cast<int>(circles.size())),
        tol_(tolerance_m),
        ws_(threadWorkspace()),
        nodes_(ws_.nodes),
        node_of_key_(ws_.node_of_key),
        blocked_(ws_.blocked),
        blocked_ready_(ws_.blocked_ready),
        order_(ws_.order),
        to_goal_(ws_.to_goal),
        open_(ws_.open) {
    ws_.reset(circles.size());
    for (const auto& c : circles)
      to_goal_.push_back(std::max(0.0, (c.center - goal).norm() - c.radius));
  }

  PlanResult run() {
    // (1) The start: every tangent from it and the direct segment to the goal.
    expand(-1, 0.0);
    while (!open_.empty()) {
      std::pop_heap(open_.begin(), open_.end(), std::greater<>());
      const Entry e = open_.back();
      open_.pop_back();
      if (e.node < 0) {
        generate(e);
        continue;
      }
      Node& k = nodes_[e.node];
      if (k.closed || e.g > k.best_g + 1e-12 * (1.0 + e.g)) continue;  // stale
      // (2) Lazy collision check of the popped node's segment.
      if (!segmentClear(e.node)) continue;
      k.closed = true;
      k.parent = e.parent;
      if (k.to == n_) return reconstruct(e.node);  // (3) first goal pop is optimal
      expand(e.node, e.g);
    }
    PlanResult r;
    r.status = PlanStatus::kUnreachable;
    r.message = "no collision-free path: the goal is enclosed by obstacles";
    return r;
  }

 private:
  /// The slot of node (from, from_s, to, to_s): one row per departure (circle and
  /// orientation, or the start), allocated when that departure is first expanded.
  int& slotOf(int from, int from_s, int to, int to_s) {
    auto& row = node_of_key_[2 * static_cast<size_t>(from + 1) + (from_s > 0 ? 1U : 0U)];
    if (row.empty()) row.assign(2 * static_cast<size_t>(n_ + 1), -1);
    return row[2 * static_cast<size_t>(to) + (to_s > 0 ? 1U : 0U)];
  }

  int nodeFor(int from, int from_s, int to, int to_s) {
    int& slot = slotOf(from, from_s, to, to_s);
    if (slot >= 0) return slot;
    Node k;
    k.from = from;
    k.from_s = from_s;
    k.to = to;
    k.to_s = to_s;
    const Eigen::Vector2d& c1 = from < 0 ? start_ : circles_[from].center;
    const double r1 = from < 0 ? 0.0 : circles_[from].radius;
    const Eigen::Vector2d& c2 = to == n_ ? goal_ : circles_[to].center;
    const double r2 = to == n_ ? 0.0 : circles_[to].radius;
    if (from < 0 && to == n_) {
      k.exists = true;
      k.depart = start_;
      k.arrive = goal_;
    } else if (const auto t = directedTangent(c1, r1, from_s, c2, r2, to_s)) {
      k.exists = true;
      k.depart = t->from;
      k.arrive = t->to;
    }
    if (k.exists) {
      // A start or goal on a circle's boundary gives a zero-length tangent: keep the exact
      // point so that the path starts and ends where it was asked to.
      if (from < 0) k.depart = start_;
      if (to == n_) k.arrive = goal_;
      k.length = (k.arrive - k.depart).norm();
      if (from >= 0) k.depart_rad = angleOf(k.depart - c1);
      if (to < n_) k.arrive_rad = angleOf(k.arrive - c2);
    }
    slot = static_cast<int>(nodes_.size());
    nodes_.push_back(k);
    return slot;
  }

  void pushEntry(const Entry& e) {
    open_.push_back(e);
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  }

  void push(int node, int parent, double g) {
    Node& k = nodes_[node];
    if (!k.exists || k.closed || g >= k.best_g) return;
    k.best_g = g;
    pushEntry(Entry{g + (k.arrive - goal_).norm(), g, node, parent, 0});
  }

  /// Expands node `p` (-1: the start), reached at cost g: the edge to the goal now, the
  /// edges to other circles through a generator (see the file comment).
  void expand(int p, double g) {
    const int i = p < 0 ? -1 : nodes_[p].to;
    const int s = p < 0 ? 0 : nodes_[p].to_s;
    relax(p, g, nodeFor(i, s, n_, 0));
    const auto& order = candidatesOf(i);
    if (!order.empty()) pushEntry(Entry{g + order[0].bound, g, -1, p, 0});
  }

  /// Pops of a generator: both tangents to the next candidate circle, then the generator
  /// again at the following candidate's bound.
  void generate(const Entry& e) {
    const int p = e.parent;
    const int i = p < 0 ? -1 : nodes_[p].to;
    const int s = p < 0 ? 0 : nodes_[p].to_s;
    const auto& order = candidatesOf(i);
    const int j = order[static_cast<size_t>(e.next)].circle;
    relax(p, e.g, nodeFor(i, s, j, 1));
    relax(p, e.g, nodeFor(i, s, j, -1));
    const size_t next = static_cast<size_t>(e.next) + 1;
    if (next < order.size()) {
      pushEntry(Entry{e.g + order[next].bound, e.g, -1, p, static_cast<int>(next)});
    }
  }

  /// Pushes the edge from node p (reached at cost g) to node k when it improves k.
  void relax(int p, double g, int k) {
    const Node& node = nodes_[k];
    if (!node.exists || node.closed || node.segment_ok == 0) return;
    double cost = g + node.length;
    if (p >= 0) {
      const Node& from = nodes_[p];
      cost += circles_[from.to].radius * sweepBetween(from.arrive_rad, node.depart_rad, from.to_s);
    }
    if (cost >= node.best_g || !arcClear(p, k)) return;
    push(k, p, cost);
  }

  /// Circles to try from circle i (-1: the start), sorted by their f lower bound.
  const std::vector<Candidate>& candidatesOf(int i) {
    auto& order = order_[static_cast<size_t>(i < 0 ? n_ : i)];
    if (order.empty() && n_ > (i < 0 ? 0 : 1)) {
      const Eigen::Vector2d& c = i < 0 ? start_ : circles_[i].center;
      const double r = i < 0 ? 0.0 : circles_[i].radius;
      order.reserve(static_cast<size_t>(n_));
      for (int j = 0; j < n_; ++j) {
        if (j == i) continue;
        const double gap = std::max(0.0, (circles_[j].center - c).norm() - r - circles_[j].radius);
        order.push_back(Candidate{gap + to_goal_[j], j});
      }
      std::sort(order.begin(), order.end());
    }
    return order;
  }

  bool segmentClear(int node) {
    Node& k = nodes_[node];
    if (k.segment_ok < 0) {
      k.segment_ok = 1;
      for (int c = 0; c < n_; ++c) {
        if (c == k.from || c == k.to) continue;
        if (segmentEntersCircle(k.depart, k.arrive, circles_[c], tol_)) {
          k.segment_ok = 0;
          break;
        }
      }
    }
    return k.segment_ok == 1;
  }

  /// The arc on the parent's circle from the parent's arrival to this node's departure.
  bool arcClear(int parent, int node) {
    if (parent < 0) return true;
    const Node& p = nodes_[parent];
    const Node& k = nodes_[node];
    const int i = p.to;
    const double sweep = p.to_s * sweepBetween(p.arrive_rad, k.depart_rad, p.to_s);
    const double angular_tol = tol_ / circles_[i].radius;
    for (const auto& interval : blockedIntervals(i)) {
      if (arcOverlaps(p.arrive_rad, sweep, interval, angular_tol)) return false;
    }
    return true;
  }

  const std::vector<AngularInterval>& blockedIntervals(int i) {
    if (!blocked_ready_[i]) {
      for (int c = 0; c < n_; ++c) {
        if (c == i) continue;
        if (const auto interval = boundaryInside(circles_[i], circles_[c])) {
          blocked_[i].push_back(*interval);
        }
      }
      blocked_ready_[i] = true;
    }
    return blocked_[i];
  }

  PlanResult reconstruct(int goal_node) {
    std::vector<Segment> reversed;
    for (int k = goal_node; k >= 0; k = nodes_[k].parent) {
      const Node& node = nodes_[k];
      if (node.length > 0.0) reversed.push_back(Segment::line(node.depart, node.arrive));
      if (node.parent >= 0) {
        const Node& p = nodes_[node.parent];
        const Circle& c = circles_[p.to];
        const double sweep = p.to_s * sweepBetween(p.arrive_rad, node.depart_rad, p.to_s);
        if (std::abs(sweep) * c.radius > 0.0) {
          reversed.push_back(Segment::arc(c.center, c.radius, p.arrive_rad, sweep));
        }
      }
    }
    PlanResult r;
    r.path.segments.assign(reversed.rbegin(), reversed.rend());
    if (r.path.segments.empty()) r.path.segments.push_back(Segment::line(start_, goal_));
    return r;
  }

  Eigen::Vector2d start_;
  Eigen::Vector2d goal_;
  const std::vector<Circle>& circles_;
  int n_;
  double tol_;
  Workspace& ws_;
  std::vector<Node>& nodes_;
  std::vector<std::vector<int>>& node_of_key_;
  std::vector<std::vector<AngularInterval>>& blocked_;
  std::vector<char>& blocked_ready_;
  std::vector<std::vector<Candidate>>& order_;
  std::vector<double>& to_goal_;
  std::vector<Entry>& open_;
};

}  // namespace

PlanResult planExact(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m) {
  return TangentGraphSearch(start, goal, circles, tolerance_m).run();
}

}  // namespace nav_tangent
