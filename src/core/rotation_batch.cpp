#include "core/rotation_batch.h"

#include "core/rotation_kernels.h"

namespace mm {

namespace {

using detail::kLaneCount;
using detail::Lanes;

// The sign flips of toQuatMotion: q[f] . q[f - 1] >= 0, in the order of Eigen's SSE2 dot over (x, y, z, w).
void alignOverTime(QuatSeries& q) {
  double* w = q.c[0].data();
  double* x = q.c[1].data();
  double* y = q.c[2].data();
  double* z = q.c[3].data();
  for (int f = 1; f < q.size(); ++f)
    if ((x[f] * x[f - 1] + z[f] * z[f - 1]) + (y[f] * y[f - 1] + w[f] * w[f - 1]) < 0.0)
      w[f] = -w[f], x[f] = -x[f], y[f] = -y[f], z[f] = -z[f];
}

}  // namespace

void eulerToQuaternions(const RotationLayout& l, const double* values, std::ptrdiff_t stride, int n, QuatSeries& q) {
  q.resize(n);
  int f = 0;
  if (l.count > 0) {
    for (; f + kLaneCount <= n; f += kLaneCount) {
      const double* row = values + f * stride;
      Lanes a[3];
      bool inRange = true;
      for (int s = 0; s < l.count; ++s) {
        a[s] = detail::gather(row + l.column[static_cast<size_t>(s)], stride);
        const Lanes h = 0.5 * a[s];
        inRange &= detail::all((h < 1e6) & (h > -1e6));  // sinCos's own range (beyond it: the library)
      }
      if (!inRange) break;
      Lanes out[4];
      detail::eulerQuaternionKernel<Lanes>(l, a, out);
      for (int i = 0; i < 4; ++i) detail::store(q.c[static_cast<size_t>(i)].data() + f, out[i]);
    }
  }
  for (; f < n; ++f) q.set(f, eulerToQuaternion(l, values + f * stride));
  alignOverTime(q);
}

void displacementLogs(const QuatSeries& q, VectorSeries& omega) {
  const int count = q.size() > 0 ? q.size() - 1 : 0;
  for (std::vector<double>& v : omega) v.resize(static_cast<size_t>(count));
  int f = 0;
  for (; f + kLaneCount <= count; f += kLaneCount) {
    Lanes a[4], b[4], d[4], v[3];
    for (int i = 0; i < 4; ++i) {
      a[i] = detail::load(q.c[static_cast<size_t>(i)].data() + f);
      b[i] = detail::load(q.c[static_cast<size_t>(i)].data() + f + 1);
    }
    for (int i = 1; i < 4; ++i) a[i] = -a[i];  // the conjugate
    detail::productKernel<Lanes>(a, b, d);
    if (detail::all(detail::logSeriesApplies<Lanes>(d))) {
      detail::logSeriesKernel<Lanes>(d, v);
      for (int i = 0; i < 3; ++i) detail::store(omega[static_cast<size_t>(i)].data() + f, v[i]);
      continue;
    }
    for (int lane = 0; lane < kLaneCount; ++lane) {
      const Eigen::Vector3d o = logMap(Eigen::Quaterniond(d[0][lane], d[1][lane], d[2][lane], d[3][lane]));
      for (int i = 0; i < 3; ++i) omega[static_cast<size_t>(i)][static_cast<size_t>(f + lane)] = o[i];
    }
  }
  for (; f < count; ++f) {
    double a[4], b[4], d[4];
    for (int i = 0; i < 4; ++i) {
      a[i] = (i == 0 ? 1.0 : -1.0) * q.c[static_cast<size_t>(i)][static_cast<size_t>(f)];
      b[i] = q.c[static_cast<size_t>(i)][static_cast<size_t>(f + 1)];
    }
    detail::productKernel<double>(a, b, d);
    const Eigen::Vector3d o = logMap(Eigen::Quaterniond(d[0], d[1], d[2], d[3]));
    for (int i = 0; i < 3; ++i) omega[static_cast<size_t>(i)][static_cast<size_t>(f)] = o[i];
  }
}

void applyDisplacements(const QuatSeries& q, const std::vector<int>& frames, const VectorSeries& v, QuatSeries& out) {
  const int m = static_cast<int>(frames.size());
  out.resize(m);
  int i = 0;
  for (; i + kLaneCount <= m; i += kLaneCount) {
    Lanes a[4], e[4], r[4], t[3];
    for (int k = 0; k < 4; ++k) {
      const double* c = q.c[static_cast<size_t>(k)].data();
      const int* fr = frames.data() + i;
      a[k] = Lanes{c[fr[0]], c[fr[1]]};
    }
    for (int k = 0; k < 3; ++k) t[k] = detail::load(v[static_cast<size_t>(k)].data() + i);
    if (detail::all(detail::expSeriesApplies<Lanes>(t))) {
      detail::expSeriesKernel<Lanes>(t, e);
    } else {
      for (int lane = 0; lane < kLaneCount; ++lane) {
        const Eigen::Quaterniond x = expMap(Eigen::Vector3d(t[0][lane], t[1][lane], t[2][lane]));
        e[0][lane] = x.w(), e[1][lane] = x.x(), e[2][lane] = x.y(), e[3][lane] = x.z();
      }
    }
    detail::productKernel<Lanes>(a, e, r);
    detail::normalizeKernel<Lanes>(r);
    for (int k = 0; k < 4; ++k) detail::store(out.c[static_cast<size_t>(k)].data() + i, r[k]);
  }
  for (; i < m; ++i) {
    const size_t s = static_cast<size_t>(i);
    const Eigen::Quaterniond x = expMap(Eigen::Vector3d(v[0][s], v[1][s], v[2][s]));
    const double e[4] = {x.w(), x.x(), x.y(), x.z()};
    double a[4], r[4];
    for (int k = 0; k < 4; ++k) a[k] = q.c[static_cast<size_t>(k)][static_cast<size_t>(frames[s])];
    detail::productKernel<double>(a, e, r);
    detail::normalizeKernel<double>(r);
    for (int k = 0; k < 4; ++k) out.c[static_cast<size_t>(k)][s] = r[k];
  }
}

void quaternionsToEuler(const RotationLayout& l, const QuatSeries& q, const double* seed, double* values,
                        std::ptrdiff_t stride) {
  const int n = q.size();
  const auto rowOf = [&](int f) { return values + f * stride; };
  const auto previousOf = [&](int f) { return f > 0 ? rowOf(f - 1) : seed; };
  if (l.count != 3) {
    for (int f = 0; f < n; ++f) quaternionToEuler(l, q.at(f), previousOf(f), rowOf(f));
    return;
  }
  // The candidates of every frame at once (they do not depend on the previous frame), then the choices in order.
  std::array<std::vector<double>, 6> candidates;
  for (std::vector<double>& c : candidates) c.resize(static_cast<size_t>(n));
  std::vector<unsigned char> held(static_cast<size_t>(n), 0);
  int f = 0;
  for (; f + kLaneCount <= n; f += kLaneCount) {
    Lanes in[4], first[3], second[3];
    for (int i = 0; i < 4; ++i) in[i] = detail::load(q.c[static_cast<size_t>(i)].data() + f);
    const auto ok = detail::threeDofCandidates<Lanes>(l, in, first, second);
    for (int s = 0; s < 3; ++s) {
      detail::store(candidates[static_cast<size_t>(s)].data() + f, first[s]);
      detail::store(candidates[static_cast<size_t>(s + 3)].data() + f, second[s]);
    }
    for (int lane = 0; lane < kLaneCount; ++lane) held[static_cast<size_t>(f + lane)] = ok[lane] != 0;
  }
  for (; f < n; ++f) {
    const size_t i = static_cast<size_t>(f);
    const double in[4] = {q.c[0][i], q.c[1][i], q.c[2][i], q.c[3][i]};
    double first[3], second[3];
    held[i] = detail::threeDofCandidates<double>(l, in, first, second);
    for (int s = 0; s < 3; ++s) candidates[static_cast<size_t>(s)][i] = first[s], candidates[static_cast<size_t>(s + 3)][i] = second[s];
  }
  for (f = 0; f < n; ++f) {
    const size_t i = static_cast<size_t>(f);
    if (!held[i]) {
      quaternionToEuler(l, q.at(f), previousOf(f), rowOf(f));
      continue;
    }
    double first[3], second[3];
    for (int s = 0; s < 3; ++s) first[s] = candidates[static_cast<size_t>(s)][i], second[s] = candidates[static_cast<size_t>(s + 3)][i];
    detail::chooseNearest(l, first, second, previousOf(f), rowOf(f));
  }
}

}  // namespace mm
