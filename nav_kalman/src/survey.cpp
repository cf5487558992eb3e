// The reflector survey: a batch least-squares over the drive (survey.h).
#include "nav_kalman/survey.h"

#include "survey_model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include <nav_world/common.h>

namespace nav_kalman {

using nav_world::wrapPi;

using survey_model::compose;
using survey_model::dRotT;
using survey_model::Odometry;
using survey_model::predict;
using survey_model::Prediction;
using survey_model::rotT;

namespace {

struct Observation {
  int node = 0;
  double t = 0.0;
  double range = 0.0, bearing = 0.0;
  double sigma_range = 0.0, sigma_bearing = 0.0;
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();  ///< nav200_link in the node's base_link
  int id = -1;                                       ///< associated reflector
  bool outlier = false;
};

struct Reflector {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  bool anchor = false, found = false, has_prior = false;
  Eigen::Vector2d prior = Eigen::Vector2d::Zero();
  int var = -1;  ///< index of its block among the reflector variables (-1: fixed)
};

class Problem {
 public:
  Problem(const SurveyInput& in, const SurveyOptions& o) : in_(in), o_(o), odo_(in.wheels, o) {}

  SurveyResult run(const SurveyProgress& progress);

 private:
  void addNodes(double until_t);
  void refreshIncrements();
  void associate(size_t from_obs);
  Eigen::Vector2d mapPoint(const Observation& ob) const;
  int discover();
  void solve();
  double linearize(bool build, Eigen::SparseMatrix<double>* H, Eigen::VectorXd* g) const;
  double obsChi2(const Observation& ob) const;
  void apply(const Eigen::VectorXd& dx);
  int variables() const { return 3 * static_cast<int>(nodes_.size()) + 2 * reflector_vars_ + 2; }
  void numberReflectors();
  SurveyResult result();

  const SurveyInput& in_;
  const SurveyOptions& o_;
  Odometry odo_;
  std::vector<const ReflectorScan*> scans_;  ///< within the odometry's span
  std::vector<double> node_t_;
  std::vector<Eigen::Vector3d> nodes_;
  std::vector<Odometry::Increment> increments_;  ///< node k -> k + 1
  std::vector<Observation> obs_;
  std::map<int, Reflector> refl_;
  int reflector_vars_ = 0;
  double kl_ = 0.0, kr_ = 0.0;
  Eigen::Vector3d start_at_node0_ = Eigen::Vector3d::Zero();
  int iterations_ = 0;
  int next_id_ = 1;
};

void Problem::numberReflectors() {
  reflector_vars_ = 0;
  for (auto& [id, r] : refl_) r.var = r.anchor ? -1 : reflector_vars_++;
}

void Problem::addNodes(double until_t) {
  while (node_t_.size() < scans_.size() && scans_[node_t_.size()]->stamp_s <= until_t) {
    const ReflectorScan& s = *scans_[node_t_.size()];
    const int k = static_cast<int>(node_t_.size());
    if (k == 0) {
      // Dead reckoning from the start pose to the first revolution.
      const double t0 = std::max(in_.start_t_s, odo_.first());
      nodes_.push_back(t0 <= s.stamp_s
                           ? compose(in_.start_pose, odo_.between(t0, s.stamp_s, kl_, kr_).z)
                           : in_.start_pose);
      start_at_node0_ = nodes_.back();
    } else {
      increments_.push_back(odo_.between(node_t_.back(), s.stamp_s, kl_, kr_));
      nodes_.push_back(compose(nodes_.back(), increments_.back().z));
    }
    node_t_.push_back(s.stamp_s);
    const Eigen::Vector3d mount(o_.mount.x_m, o_.mount.y_m, o_.mount.yaw_rad);
    for (size_t i = 0; i < s.range_m.size(); ++i) {
      const double r = s.range_m[i], b = s.bearing_rad[i];
      if (!std::isfinite(r) || !std::isfinite(b) || r <= 0.0) continue;
      Observation ob;
      ob.node = k;
      ob.t = s.stamp_s + s.scan_time_s *
                             std::fmod(std::fmod(b, 2 * nav_world::kPi) + 2 * nav_world::kPi,
                                       2 * nav_world::kPi) /
                             (2 * nav_world::kPi);
      ob.range = r;
      ob.bearing = b;
      ob.sigma_range = std::max(o_.range_sigma_min_m, o_.range_sigma_fraction * r);
      ob.sigma_bearing = o_.bearing_sigma_rad;
      ob.sensor = compose(odo_.between(s.stamp_s, ob.t, kl_, kr_).z, mount);
      obs_.push_back(ob);
    }
  }
}

void Problem::refreshIncrements() {
  // The scales moved: the increments (and the head's motion within each revolution) again.
  for (size_t k = 0; k + 1 < node_t_.size(); ++k)
    increments_[k] = odo_.between(node_t_[k], node_t_[k + 1], kl_, kr_);
  const Eigen::Vector3d mount(o_.mount.x_m, o_.mount.y_m, o_.mount.yaw_rad);
  for (auto& ob : obs_)
    ob.sensor = compose(odo_.between(node_t_[ob.node], ob.t, kl_, kr_).z, mount);
}

Eigen::Vector2d Problem::mapPoint(const Observation& ob) const {
  const Eigen::Vector3d s = compose(nodes_[ob.node], ob.sensor);
  return s.head<2>() +
         ob.range * Eigen::Vector2d(std::cos(s.z() + ob.bearing), std::sin(s.z() + ob.bearing));
}

void Problem::associate(size_t from_obs) {
  for (size_t i = from_obs; i < obs_.size(); ++i) {
    Observation& ob = obs_[i];
    const Eigen::Vector3d s = compose(nodes_[ob.node], ob.sensor);
    const Eigen::Vector2d ray(std::cos(s.z() + ob.bearing), std::sin(s.z() + ob.bearing));
    const Eigen::Vector2d q = s.head<2>() + ob.range * ray;
    // Across the ray the bearing is sharp; along it the range noise (up to a few
    // percent) is allowed for on top of the radius.
    double best = o_.association_radius_m;
    int best_id = -1;
    for (const auto& [id, r] : refl_) {
      const Eigen::Vector2d d = r.p - q;
      const double along = d.dot(ray), across = d.x() * ray.y() - d.y() * ray.x();
      const double score =
          std::hypot(across, std::max(0.0, std::abs(along) - 3.0 * ob.sigma_range));
      if (score < best) {
        best = score;
        best_id = id;
      }
    }
    if (best_id != ob.id) ob.outlier = false;
    ob.id = best_id;
  }
}

int Problem::discover() {
  // Unassociated observations in clusters: reflectors the starting map lacks.
  std::vector<int> pool;
  for (size_t i = 0; i < obs_.size(); ++i)
    if (obs_[i].id < 0) pool.push_back(static_cast<int>(i));
  const size_t cap = 6000;  // a bound on the O(n^2) neighbour count
  if (pool.size() > cap) {
    std::vector<int> thinned;
    const double step = static_cast<double>(pool.size()) / cap;
    for (size_t j = 0; j < cap; ++j)
      thinned.push_back(pool[static_cast<size_t>(static_cast<double>(j) * step)]);
    pool.swap(thinned);
  }
  std::vector<Eigen::Vector2d> q;
  q.reserve(pool.size());
  for (int i : pool) q.push_back(mapPoint(obs_[i]));
  std::vector<bool> taken(pool.size(), false);
  const double r2 = o_.new_cluster_radius_m * o_.new_cluster_radius_m;
  int found = 0;
  for (;;) {
    int best = -1, best_n = 0;
    for (size_t a = 0; a < q.size(); ++a) {
      if (taken[a]) continue;
      int n = 0;
      for (size_t b = 0; b < q.size(); ++b) n += !taken[b] && (q[a] - q[b]).squaredNorm() <= r2;
      if (n > best_n) {
        best_n = n;
        best = static_cast<int>(a);
      }
    }
    if (best < 0 || best_n < o_.new_min_observations) break;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    std::vector<size_t> members;
    for (size_t b = 0; b < q.size(); ++b) {
      if (taken[b] || (q[best] - q[b]).squaredNorm() > r2) continue;
      members.push_back(b);
      sum += q[b];
      t_min = std::min(t_min, obs_[pool[b]].t);
      t_max = std::max(t_max, obs_[pool[b]].t);
    }
    // Everything the new reflector will take (its range scatter too), so that the tail of
    // one cluster never becomes a second reflector.
    const Eigen::Vector2d centre = sum / static_cast<double>(members.size());
    for (size_t b = 0; b < q.size(); ++b)
      if ((q[b] - centre).norm() <= o_.association_radius_m + 3.0 * obs_[pool[b]].sigma_range)
        taken[b] = true;
    if (t_max - t_min < o_.new_min_span_s) continue;  // a passing glint, not a reflector
    Reflector r;
    r.p = centre;
    r.found = true;
    r.has_prior = true;  // weak, for the conditioning only
    r.prior = r.p;
    refl_[next_id_++] = r;
    ++found;
  }
  if (found) numberReflectors();
  return found;
}

double Problem::obsChi2(const Observation& ob) const {
  const auto& r = refl_.at(ob.id);
  const Prediction pr = predict(nodes_[ob.node], ob.sensor, r.p);
  const double er = (pr.range - ob.range) / ob.sigma_range;
  const double eb = wrapPi(pr.bearing - ob.bearing) / ob.sigma_bearing;
  return er * er + eb * eb;
}

double Problem::linearize(bool build, Eigen::SparseMatrix<double>* H, Eigen::VectorXd* g) const {
  const int n = variables();
  const int scale_var = n - 2;
  std::vector<Eigen::Triplet<double>> trip;
  if (build) {
    trip.reserve(obs_.size() * 25 + increments_.size() * 64 + 64);
    g->setZero(n);
  }
  double cost = 0.0;
  // A factor: residual e (whitened by W = L L^T the information), blocks of J by variable.
  auto add = [&](const Eigen::VectorXd& e, const Eigen::MatrixXd& info,
                 const std::vector<std::pair<int, Eigen::MatrixXd>>& blocks, double weight) {
    if (!build) return;
    for (const auto& [vi, Ji] : blocks) {
      g->segment(vi, Ji.cols()) += weight * Ji.transpose() * info * e;
      for (const auto& [vj, Jj] : blocks) {
        const Eigen::MatrixXd h = weight * Ji.transpose() * info * Jj;
        for (int a = 0; a < h.rows(); ++a)
          for (int b = 0; b < h.cols(); ++b) trip.emplace_back(vi + a, vj + b, h(a, b));
      }
    }
  };
  const double k = o_.huber_sigmas;
  for (const auto& ob : obs_) {
    if (ob.id < 0 || ob.outlier) continue;
    const auto& r = refl_.at(ob.id);
    const Prediction pr = predict(nodes_[ob.node], ob.sensor, r.p);
    Eigen::Vector2d e(pr.range - ob.range, wrapPi(pr.bearing - ob.bearing));
    const Eigen::Vector2d inv(1.0 / (ob.sigma_range * ob.sigma_range),
                              1.0 / (ob.sigma_bearing * ob.sigma_bearing));
    const double s = std::sqrt(e.dot(inv.cwiseProduct(e)));
    const double w = s <= k ? 1.0 : k / s;  // Huber, by reweighting
    cost += s <= k ? s * s : 2.0 * k * s - k * k;
    if (!build) continue;
    std::vector<std::pair<int, Eigen::MatrixXd>> blocks{{3 * ob.node, pr.dx}};
    if (r.var >= 0) blocks.emplace_back(3 * static_cast<int>(nodes_.size()) + 2 * r.var, pr.dp);
    add(e, inv.asDiagonal().toDenseMatrix(), blocks, w);
  }
  for (size_t kk = 0; kk < increments_.size(); ++kk) {
    const auto& inc = increments_[kk];
    const Eigen::Vector3d& a = nodes_[kk];
    const Eigen::Vector3d& b = nodes_[kk + 1];
    const Eigen::Vector2d d = b.head<2>() - a.head<2>();
    Eigen::Vector3d h;
    h.head<2>() = rotT(a.z()) * d;
    h.z() = wrapPi(b.z() - a.z());
    Eigen::Vector3d e = h - inc.z;
    e.z() = wrapPi(e.z());
    const Eigen::Matrix3d info = inc.cov.inverse();
    cost += e.dot(info * e);
    if (!build) continue;
    Eigen::Matrix3d Ja = Eigen::Matrix3d::Zero(), Jb = Eigen::Matrix3d::Zero();
    Ja.topLeftCorner<2, 2>() = -rotT(a.z());
    Ja.block<2, 1>(0, 2) = dRotT(a.z()) * d;
    Ja(2, 2) = -1.0;
    Jb.topLeftCorner<2, 2>() = rotT(a.z());
    Jb(2, 2) = 1.0;
    add(e, info,
        {{3 * static_cast<int>(kk), Ja},
         {3 * static_cast<int>(kk + 1), Jb},
         {scale_var, -inc.dz_dk}},
        1.0);
  }
  // Priors: the start pose, the starting map, the wheel scales.
  {
    Eigen::Vector3d e = nodes_[0] - start_at_node0_;
    e.z() = wrapPi(e.z());
    const Eigen::Vector3d inv(1 / (o_.start_sigma_m * o_.start_sigma_m),
                              1 / (o_.start_sigma_m * o_.start_sigma_m),
                              1 / (o_.start_sigma_rad * o_.start_sigma_rad));
    cost += e.dot(inv.cwiseProduct(e));
    add(e, inv.asDiagonal().toDenseMatrix(), {{0, Eigen::Matrix3d::Identity()}}, 1.0);
  }
  for (const auto& [id, r] : refl_) {
    if (r.var < 0 || !r.has_prior) continue;
    const Eigen::Vector2d e = r.p - r.prior;
    const double inv = 1.0 / (o_.prior_sigma_m * o_.prior_sigma_m);
    cost += inv * e.squaredNorm();
    add(e, inv * Eigen::Matrix2d::Identity(),
        {{3 * static_cast<int>(nodes_.size()) + 2 * r.var, Eigen::Matrix2d::Identity()}}, 1.0);
  }
  {
    const Eigen::Vector2d e(kl_, kr_);
    const double inv = 1.0 / (o_.wheel_scale_sigma * o_.wheel_scale_sigma);
    cost += inv * e.squaredNorm();
    add(e, inv * Eigen::Matrix2d::Identity(), {{scale_var, Eigen::Matrix2d::Identity()}}, 1.0);
  }
  if (build) {
    H->resize(n, n);
    H->setFromTriplets(trip.begin(), trip.end());
  }
  return cost;
}

void Problem::apply(const Eigen::VectorXd& dx) {
  for (size_t k = 0; k < nodes_.size(); ++k) {
    nodes_[k] += dx.segment<3>(3 * static_cast<Eigen::Index>(k));
    nodes_[k].z() = wrapPi(nodes_[k].z());
  }
  const int base = 3 * static_cast<int>(nodes_.size());
  for (auto& [id, r] : refl_)
    if (r.var >= 0) r.p += dx.segment<2>(base + 2 * r.var);
  kl_ += dx(base + 2 * reflector_vars_);
  kr_ += dx(base + 2 * reflector_vars_ + 1);
}

void Problem::solve() {
  double lambda = 1e-4;
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
  refreshIncrements();
  double cost = linearize(true, &H, &g);
  for (int it = 0; it < o_.max_iterations; ++it) {
    ++iterations_;
    Eigen::SparseMatrix<double> A = H;
    for (int i = 0; i < A.rows(); ++i) A.coeffRef(i, i) += lambda * H.coeff(i, i) + 1e-12;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success) {
      lambda *= 10.0;
      continue;
    }
    const Eigen::VectorXd dx = ldlt.solve(-g);
    // Try the step; keep it if the cost went down.
    const auto nodes = nodes_;
    const auto refl = refl_;
    const double kl = kl_, kr = kr_;
    apply(dx);
    refreshIncrements();
    const double trial = linearize(false, nullptr, nullptr);
    if (trial <= cost) {
      const bool small = dx.lpNorm<Eigen::Infinity>() < 1e-7 || cost - trial < 1e-9 * cost;
      cost = linearize(true, &H, &g);
      lambda = std::max(1e-9, lambda / 3.0);
      if (small) break;
    } else {
      nodes_ = nodes;
      refl_ = refl;
      kl_ = kl;
      kr_ = kr;
      refreshIncrements();
      lambda *= 4.0;
      if (lambda > 1e8) break;
    }
  }
}

SurveyResult Problem::run(const SurveyProgress& progress) {
  o_.validate();
  if (in_.anchors.size() < 2)
    throw std::invalid_argument(
        "SURVEY_ANCHORS: give two or three anchors (reflectors whose positions you measured): "
        "ranges and bearings fix the reflectors only relative to each other, the anchors fix "
        "the map frame");
  for (int id : in_.anchors)
    if (!in_.start_map.count(id))
      throw std::invalid_argument("SURVEY_ANCHORS: anchor " + std::to_string(id) +
                                  " is not in the starting map");
  if (in_.wheels.size() < 2)
    throw std::invalid_argument("SURVEY_NO_DATA: fewer than two wheel samples");
  for (size_t i = 1; i < in_.wheels.size(); ++i)
    if (!(in_.wheels[i].t_s > in_.wheels[i - 1].t_s))
      throw std::invalid_argument("SURVEY_NO_DATA: wheel samples not in time order");
  // The drive from the start pose on, within the odometry's span; one scan per stamp.
  const double from = std::max(odo_.first(), in_.start_t_s);
  for (const auto& s : in_.scans)
    if (s.stamp_s >= from && s.stamp_s + s.scan_time_s <= odo_.last() && !s.range_m.empty() &&
        s.range_m.size() == s.bearing_rad.size())
      scans_.push_back(&s);
  std::stable_sort(
      scans_.begin(), scans_.end(),
      [](const ReflectorScan* a, const ReflectorScan* b) { return a->stamp_s < b->stamp_s; });
  scans_.erase(std::unique(scans_.begin(), scans_.end(),
                           [](const ReflectorScan* a, const ReflectorScan* b) {
                             return !(b->stamp_s > a->stamp_s);
                           }),
               scans_.end());
  if (scans_.size() < 10)
    throw std::invalid_argument(
        "SURVEY_NO_DATA: " + std::to_string(scans_.size()) +
        " reflector scans within the odometry's time span (want 10 or more)");
  for (const auto& [id, p] : in_.start_map) {
    Reflector r;
    r.p = p;
    r.anchor = in_.anchors.count(id) > 0;
    r.has_prior = !r.anchor;
    r.prior = p;
    refl_[id] = r;
    next_id_ = std::max(next_id_, id + 1);
  }
  numberReflectors();

  const double t0 = scans_.front()->stamp_s, t1 = scans_.back()->stamp_s;
  for (double until = t0 + o_.window_s;; until += o_.window_s) {
    const size_t first_new = obs_.size();
    addNodes(until);
    associate(first_new);
    solve();
    associate(0);
    if (discover() > 0) associate(0);
    solve();
    if (progress) progress(std::min(until, t1) - t0, t1 - t0);
    if (until >= t1) break;
  }
  // The gate on the converged solution, until the set of outliers settles.
  for (int pass = 0; pass < 4; ++pass) {
    bool changed = false;
    for (auto& ob : obs_) {
      if (ob.id < 0) continue;
      const bool out = obsChi2(ob) > o_.gate_chi2;
      changed |= out != ob.outlier;
      ob.outlier = out;
    }
    if (!changed) break;
    solve();
  }
  std::set<int> seen_anchors;
  for (const auto& ob : obs_)
    if (ob.id >= 0 && !ob.outlier && refl_.at(ob.id).anchor) seen_anchors.insert(ob.id);
  if (seen_anchors.size() < 2) {
    std::string ids;
    for (int id : in_.anchors) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    throw std::invalid_argument(
        "SURVEY_ANCHORS: " + std::to_string(seen_anchors.size()) + " of the anchors (" + ids +
        ") seen in the drive; the map frame needs two: drive where they are in view, or "
        "name other anchors");
  }
  return result();
}

SurveyResult Problem::result() {
  SurveyResult res;
  res.wheel_scale_left = kl_;
  res.wheel_scale_right = kr_;
  res.iterations = iterations_;
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
  linearize(true, &H, &g);
  for (int i = 0; i < H.rows(); ++i) H.coeffRef(i, i) += 1e-12;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
  // Per reflector: residual statistics.
  std::map<int, std::array<double, 2>> sq;
  std::map<int, int> used, outliers;
  double chi2 = 0.0;
  for (const auto& ob : obs_) {
    ++res.observations;
    SurveyResidual rr;
    rr.t_s = ob.t;
    rr.id = ob.id;
    rr.outlier = ob.outlier;
    if (ob.id < 0) {
      ++res.unassociated;
      res.residuals.push_back(rr);
      continue;
    }
    const Prediction pr = predict(nodes_[ob.node], ob.sensor, refl_.at(ob.id).p);
    rr.range_m = ob.range - pr.range;
    rr.bearing_rad = wrapPi(ob.bearing - pr.bearing);
    res.residuals.push_back(rr);
    if (ob.outlier) {
      ++res.outliers;
      ++outliers[ob.id];
      continue;
    }
    ++res.used;
    ++used[ob.id];
    sq[ob.id][0] += rr.range_m * rr.range_m;
    sq[ob.id][1] += rr.bearing_rad * rr.bearing_rad;
    chi2 += obsChi2(ob);
  }
  res.reduced_chi2 = res.used > 0 ? chi2 / (2.0 * res.used) : 0.0;
  const double inflate = std::max(1.0, res.reduced_chi2);
  const int base = 3 * static_cast<int>(nodes_.size());
  for (const auto& [id, r] : refl_) {
    SurveyedReflector s;
    s.id = id;
    s.position = r.p;
    s.anchor = r.anchor;
    s.found = r.found;
    s.observations = used.count(id) ? used[id] : 0;
    s.outliers = outliers.count(id) ? outliers[id] : 0;
    s.seen = s.observations > 0;
    const auto start = in_.start_map.find(id);
    s.moved_m = start != in_.start_map.end() ? (r.p - start->second).norm() : 0.0;
    if (s.seen) {
      s.rms_range_m = std::sqrt(sq[id][0] / s.observations);
      s.rms_bearing_rad = std::sqrt(sq[id][1] / s.observations);
    }
    if (r.var >= 0 && s.seen && ldlt.info() == Eigen::Success) {
      for (int c = 0; c < 2; ++c) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(H.rows());
        e(base + 2 * r.var + c) = 1.0;
        s.covariance.col(c) = inflate * ldlt.solve(e).segment<2>(base + 2 * r.var);
      }
    }
    if (r.found && s.observations < o_.new_min_observations) {
      // A cluster that the solved trajectory no longer supports: not a reflector.
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "a cluster at (%.3f, %.3f) kept %d observations (want %d): not a reflector",
                    r.p.x(), r.p.y(), s.observations, o_.new_min_observations);
      res.notes.emplace_back(buf);
      continue;
    }
    if (!s.seen && !r.anchor)
      res.notes.push_back("reflector " + std::to_string(id) +
                          " was not seen in the drive: kept where the starting map had it");
    if (!s.seen && r.anchor)
      res.notes.push_back("anchor " + std::to_string(id) + " was not seen in the drive");
    if (r.found) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "reflector %d is new (not in the starting map) at (%.3f, %.3f)", id, r.p.x(),
                    r.p.y());
      res.notes.emplace_back(buf);
    }
    res.reflectors.push_back(s);
  }
  for (size_t k = 0; k < nodes_.size(); ++k) res.trajectory.push_back({node_t_[k], nodes_[k]});
  return res;
}

}  // namespace

SurveyResult survey(const SurveyInput& input, const SurveyOptions& options,
                    const SurveyProgress& progress) {
  Problem p(input, options);
  return p.run(progress);
}

}  // namespace nav_kalman
