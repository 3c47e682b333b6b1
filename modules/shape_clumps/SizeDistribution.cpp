#include "modules/shape_clumps/SizeDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"

namespace oobleck {

namespace {
/// Where the Gaussian variate is cut, in standard deviations.
constexpr double kCut = 3.0;
}  // namespace

SizeDistribution SizeDistribution::from_config(const ConfigNode& own, const ConfigNode& packing) {
  SizeDistribution d;
  const std::string sizes = packing.text("sizes");
  d.radius_ = own.real("radius");
  d.radius_std_ = own.real("radius_std");
  const bool bidisperse = sizes == "bidisperse";
  for (const char* key : {"size_ratio", "large_volume_share"})
    if (packing.given(key) != bidisperse)
      packing.fail(key, bidisperse ? "is needed for sizes: bidisperse."
                                   : "applies to sizes: bidisperse; this packing's sizes are " + sizes + ".");
  if (bidisperse) {
    d.kind_ = Kind::bidisperse;
    if (d.radius_std_ != 0.0)
      own.fail("radius_std", "applies to gaussian and lognormal sizes; a bidisperse packing has the two radii radius "
                             "and packing.size_ratio x radius.");
    d.ratio_ = packing.real("size_ratio");
    d.share_ = packing.real("large_volume_share");
  } else if (sizes == "lognormal") {
    d.kind_ = Kind::lognormal;
    if (!(d.radius_std_ >= 0.0)) own.fail("radius_std", "must be >= 0.");
    d.log_std_ = std::sqrt(std::log1p(d.radius_std_ * d.radius_std_ / (d.radius_ * d.radius_)));
    d.log_mean_ = std::log(d.radius_) - 0.5 * d.log_std_ * d.log_std_;
  } else if (!(d.radius_std_ >= 0.0 && kCut * d.radius_std_ < d.radius_)) {
    own.fail("radius_std", "= " + std::to_string(d.radius_std_) + " must be >= 0 and below a third of the radius (" +
                               std::to_string(d.radius_) +
                               "): the Gaussian is cut at 3 sigma and no radius may reach 0 (packing.sizes: "
                               "lognormal allows a wider spread).");
  }
  return d;
}

std::vector<double> SizeDistribution::draw(double target, const std::function<double(double, std::size_t)>& volume,
                                           std::mt19937_64& rng, double& drawn) const {
  std::vector<double> radii;
  drawn = 0.0;
  if (kind_ == Kind::bidisperse) {
    double large = 0.0;  // volume drawn in large bodies
    while (drawn < target) {
      const bool is_large = large <= share_ * drawn;
      const double r = is_large ? ratio_ * radius_ : radius_;
      const double v = volume(r, radii.size());
      radii.push_back(r);
      drawn += v;
      if (is_large) large += v;
    }
    return radii;
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  while (drawn < target) {
    const double g = std::clamp(gauss(rng), -kCut, kCut);
    const double r = kind_ == Kind::gaussian ? radius_ + radius_std_ * g : std::exp(log_mean_ + log_std_ * g);
    drawn += volume(r, radii.size());
    radii.push_back(r);
  }
  return radii;
}

double SizeDistribution::smallest() const {
  switch (kind_) {
    case Kind::gaussian: return radius_ - kCut * radius_std_;
    case Kind::lognormal: return std::exp(log_mean_ - kCut * log_std_);
    case Kind::bidisperse: return radius_;
  }
  return radius_;
}

std::string SizeDistribution::describe() const {
  std::ostringstream s;
  switch (kind_) {
    case Kind::gaussian: s << "gaussian radii " << radius_ << " +- " << radius_std_; break;
    case Kind::lognormal: s << "lognormal radii " << radius_ << " +- " << radius_std_; break;
    case Kind::bidisperse:
      s << "bidisperse radii " << radius_ << " and " << ratio_ * radius_ << ", large bodies " << share_
        << " of the volume";
      break;
  }
  return s.str();
}

}  // namespace oobleck
