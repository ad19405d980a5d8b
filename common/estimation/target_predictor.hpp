#pragma once
// Prediction of a target's position out of view, from its last measurement.
#include "kalman_filter.hpp"
#include "messages.hpp"
#include "scenario.hpp"
#include "target_path.hpp"

#include <memory>
#include <vector>

namespace uavcov {

class TargetPredictor {
 public:
  virtual ~TargetPredictor() = default;
  virtual void update(const Observation& measurement) = 0;
  // Every measurement the belief hears of, with who made it and whether the belief took it as
  // its freshest. Predictors that use only the freshest one (the default) ignore the rest; a
  // filter fuses them all.
  virtual void observe(const Observation& measurement, UavId /*observer*/, bool freshest) {
    if (freshest) update(measurement);
  }
  virtual Vec2 predict(double time) const = 0;
  // Covariance of the predicted position, m^2; zero for predictors that do not carry one.
  virtual Mat2 position_covariance(double /*time*/) const { return Mat2::Zero(); }
  // An upper bound of how fast predict() moves with time, m/s.
  virtual double speed_bound() const = 0;
  virtual std::unique_ptr<TargetPredictor> clone() const = 0;
};

// The paper's assumption: the path is known, so the measured position fixes where on the path
// the target is, and the measured speed how fast it moves along it.
class PathPredictor final : public TargetPredictor {
 public:
  explicit PathPredictor(std::shared_ptr<const TargetPath> path);
  void update(const Observation& measurement) override;
  Vec2 predict(double time) const override;
  // Paths are followed at their arc length: the measured speed along them.
  double speed_bound() const override { return measured_speed(); }
  std::unique_ptr<TargetPredictor> clone() const override;

  double measured_arc() const {
    settle();
    return arc_;
  }
  double measured_speed() const {
    settle();
    return speed_;
  }

 private:
  // A UAV merges every teammate's sightings each tick but predicts a target far less often, so
  // the projection onto the path waits until it is read: the same arithmetic on the same
  // measurement, done once instead of once per sighting.
  void settle() const;

  std::shared_ptr<const TargetPath> path_;
  Observation latest_{};
  mutable bool settled_ = true;
  mutable double arc_ = 0.0;
  mutable double speed_ = 0.0;
};

// Straight-line dead reckoning from the last measurement, kept inside the region (a target does
// not leave it): what unknown paths used before the Kalman filter below; Belief no longer uses it.
class DeadReckoningPredictor final : public TargetPredictor {
 public:
  explicit DeadReckoningPredictor(const RegionSpec& region);
  void update(const Observation& measurement) override;
  Vec2 predict(double time) const override;
  // Keeping it inside the region only slows it.
  double speed_bound() const override { return last_.velocity.norm(); }
  std::unique_ptr<TargetPredictor> clone() const override;

 private:
  RegionSpec region_;
  Observation last_;
};

// Without a known path: the constant-velocity Kalman filter of kalman_filter.hpp, fed with every
// measurement of the team. Measurements arrive late (teammates' one tick later, snapshots later
// still), duplicated (a snapshot repeats what the state channel delivered) and out of order, yet
// teammates that heard the same measurements must hold the same estimate. So the filter runs
// over the measurements sorted by (time, observer), duplicates dropped: those of the last
// `reorder_window` seconds are kept with their posteriors, and a late one is inserted in place
// and the chain re-run from there. Older ones are folded into an anchor; a measurement from
// before the anchor comes too late and is ignored.
class KalmanPredictor final : public TargetPredictor {
 public:
  KalmanPredictor(const RegionSpec& region, const KalmanConfig& config,
                  double reorder_window = 2.0);
  void update(const Observation& measurement) override { observe(measurement, 0, true); }
  void observe(const Observation& measurement, UavId observer, bool freshest) override;
  Vec2 predict(double time) const override;
  Mat2 position_covariance(double time) const override;
  // The estimated velocity's: keeping the prediction inside the region only slows it.
  double speed_bound() const override;
  std::unique_ptr<TargetPredictor> clone() const override;

  // The posterior after the newest measurement.
  const KalmanEstimate& estimate() const;
  // The estimate moved to `time` without a measurement (not clamped to the region).
  KalmanEstimate estimate_at(double time) const;
  std::size_t pending() const { return steps_.size(); }

 private:
  struct Step {
    UavId observer = 0;
    Vec4 z = Vec4::Zero();
    KalmanEstimate posterior;
  };
  void rerun_from(std::size_t index);

  RegionSpec region_;
  KalmanConfig config_;
  Mat4 R_;
  double window_;
  bool has_anchor_ = false;
  KalmanEstimate anchor_;
  std::vector<Step> steps_;  // sorted by (time, observer)
};

}  // namespace uavcov
