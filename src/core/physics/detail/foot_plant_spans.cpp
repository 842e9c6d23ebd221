#include "core/physics/detail/foot_plant_spans.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mm::detail {

std::vector<FootPin> findPlantSpans(const ContactMask& contacts, const Eigen::MatrixXd& origins,
                                    const std::vector<int>& pointJoints, const std::vector<double>& heights,
                                    int bridgeFrames) {
  std::vector<FootPin> pins;
  for (size_t p = 0; p < contacts.size(); ++p) {
    const std::vector<unsigned char>& row = contacts[p];
    const int column = 3 * pointJoints[p];
    const int n = static_cast<int>(row.size());
    auto contact = [&](int f) { return f < n && row[static_cast<size_t>(f)] != 0; };
    for (int f = 0; f < n;) {
      if (!contact(f)) {
        ++f;
        continue;
      }
      FootPin pin;
      pin.point = static_cast<int>(p);
      pin.firstFrame = f;
      double x = 0.0, z = 0.0, count = 0.0;
      // The run, and the runs after gaps of at most bridgeFrames: the mean over the contact frames only.
      for (int gap = 0; f < n && gap <= bridgeFrames; ++f) {
        if (!contact(f)) {
          ++gap;
          continue;
        }
        gap = 0;
        pin.lastFrame = f;
        x += origins(f, column);
        z += origins(f, column + 2);
        count += 1.0;
      }
      f = pin.lastFrame + 1;
      pin.position = Eigen::Vector3d(x / count, heights[p], z / count);
      pins.push_back(pin);
    }
  }
  return pins;
}

void plantFitBallPins(int anklePoint, int ballPoint, double footLength, std::vector<FootPin>& pins) {
  for (FootPin& ball : pins) {
    if (ball.point != ballPoint) continue;
    const FootPin* ankle = nullptr;
    int most = 0;
    for (const FootPin& a : pins) {
      const int overlap = std::min(a.lastFrame, ball.lastFrame) - std::max(a.firstFrame, ball.firstFrame) + 1;
      if (a.point == anklePoint && overlap > most) {
        most = overlap;
        ankle = &a;
      }
    }
    if (!ankle) continue;
    const double dy = ball.position.y() - ankle->position.y();
    const Eigen::Vector2d across(ball.position.x() - ankle->position.x(), ball.position.z() - ankle->position.z());
    if (std::abs(dy) >= footLength || !(across.norm() > 0.0)) continue;
    const Eigen::Vector2d fitted = across.normalized() * std::sqrt(footLength * footLength - dy * dy);
    ball.position.x() = ankle->position.x() + fitted.x();
    ball.position.z() = ankle->position.z() + fitted.y();
  }
}

double plantFadeWeight(int distance, int fadeFrames) {
  if (distance <= 0) return 1.0;
  if (distance > fadeFrames) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * distance / (fadeFrames + 1.0)));
}

std::vector<std::vector<PlantFrame>> plantFrames(const std::vector<FootPin>& pins, int points, int frames,
                                                 int fadeFrames) {
  std::vector<std::vector<PlantFrame>> out(static_cast<size_t>(points),
                                           std::vector<PlantFrame>(static_cast<size_t>(frames)));
  auto addFade = [&](int pin, int f, int boundary) {
    const double w = plantFadeWeight(std::abs(f - boundary), fadeFrames);
    if (f < 0 || f >= frames || !(w > 0.0)) return;
    PlantFrame& at = out[static_cast<size_t>(pins[static_cast<size_t>(pin)].point)][static_cast<size_t>(f)];
    if (at.inside >= 0) return;
    at.fades[at.fades[0].pin < 0 ? 0 : 1] = PlantFade{pin, boundary, w};
    at.weight = std::min(1.0, at.weight + w);
  };
  for (size_t k = 0; k < pins.size(); ++k) {
    const FootPin& s = pins[k];
    for (int f = s.firstFrame; f <= s.lastFrame; ++f) {
      PlantFrame& at = out[static_cast<size_t>(s.point)][static_cast<size_t>(f)];
      at.inside = static_cast<int>(k);
      at.weight = 1.0;
    }
  }
  // Spans of one point do not overlap, so a frame outside them gets at most the fade-out of the span before it and
  // the fade-in of the span after it (in this order).
  for (size_t k = 0; k < pins.size(); ++k)
    for (int d = 1; d <= fadeFrames; ++d) {
      addFade(static_cast<int>(k), pins[k].lastFrame + d, pins[k].lastFrame);
    }
  for (size_t k = 0; k < pins.size(); ++k)
    for (int d = 1; d <= fadeFrames; ++d) addFade(static_cast<int>(k), pins[k].firstFrame - d, pins[k].firstFrame);
  return out;
}

Eigen::Vector3d plantCorrection(const PlantFrame& at, const std::vector<FootPin>& pins, const Eigen::MatrixXd& origins,
                                int joint, const std::vector<double>& lowering, int f) {
  auto position = [&](int g) {
    Eigen::Vector3d x = origins.row(g).segment<3>(3 * joint).transpose();
    if (!lowering.empty()) x.y() -= lowering[static_cast<size_t>(g)];
    return x;
  };
  if (at.inside >= 0) return pins[static_cast<size_t>(at.inside)].position - position(f);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (const PlantFade& fade : at.fades) {
    if (fade.pin < 0) continue;
    sum += fade.weight * (pins[static_cast<size_t>(fade.pin)].position - position(fade.boundary));
    weights += fade.weight;
  }
  return weights > 1.0 ? Eigen::Vector3d(sum / weights) : sum;
}

std::vector<double> plantBallHold(const std::vector<PlantFrame>& ankle, const std::vector<PlantFrame>& ball) {
  const int n = static_cast<int>(ball.size());
  constexpr double kFree = -1.0;  // neither point inside a span
  std::vector<double> set(ball.size(), kFree), hold(ball.size(), 1.0);
  for (size_t f = 0; f < ball.size(); ++f)
    if (ball[f].inside >= 0) set[f] = 1.0;
    else if (!ankle.empty() && ankle[f].inside >= 0) set[f] = 0.0;
  int before = -1;
  for (int f = 0; f < n; ++f) {
    if (set[static_cast<size_t>(f)] != kFree) {
      hold[static_cast<size_t>(f)] = set[static_cast<size_t>(f)];
      before = f;
      continue;
    }
    int after = f;
    while (after < n && set[static_cast<size_t>(after)] == kFree) ++after;
    for (int g = f; g < after; ++g) {
      if (before >= 0 && after < n) {
        const double t = static_cast<double>(g - before) / (after - before);
        const double from = set[static_cast<size_t>(before)], to = set[static_cast<size_t>(after)];
        hold[static_cast<size_t>(g)] = from + (to - from) * 0.5 * (1.0 - std::cos(std::numbers::pi * t));
      } else if (before >= 0 || after < n) {
        hold[static_cast<size_t>(g)] = set[static_cast<size_t>(before >= 0 ? before : after)];
      }
    }
    f = after - 1;
  }
  return hold;
}

std::vector<double> smoothPlantLowering(const std::vector<double>& required, int radius) {
  const int n = static_cast<int>(required.size());
  if (radius <= 0 || n == 0) return required;
  std::vector<double> widened(required.size(), 0.0), out(required.size(), 0.0);
  for (int f = 0; f < n; ++f)
    for (int g = std::max(0, f - radius); g <= std::min(n - 1, f + radius); ++g)
      widened[static_cast<size_t>(f)] = std::max(widened[static_cast<size_t>(f)], required[static_cast<size_t>(g)]);
  for (int f = 0; f < n; ++f) {
    double sum = 0.0, weights = 0.0;
    for (int g = std::max(0, f - radius); g <= std::min(n - 1, f + radius); ++g) {
      const double w = plantFadeWeight(std::abs(g - f), radius);
      sum += w * widened[static_cast<size_t>(g)];
      weights += w;
    }
    out[static_cast<size_t>(f)] = std::max(sum / weights, required[static_cast<size_t>(f)]);  // not a rounding below
  }
  return out;
}

}  // namespace mm::detail
