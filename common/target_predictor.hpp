#pragma once
// Prediction of a target's position out of view, from its last measurement.
#include "messages.hpp"
#include "scenario.hpp"
#include "target_path.hpp"

#include <memory>

namespace uavcov {

class TargetPredictor {
 public:
  virtual ~TargetPredictor() = default;
  virtual void update(const Observation& measurement) = 0;
  virtual Vec2 predict(double time) const = 0;
  virtual std::unique_ptr<TargetPredictor> clone() const = 0;
};

// The paper's assumption: the path is known, so the measured position fixes where on the path
// the target is, and the measured speed how fast it moves along it.
class PathPredictor final : public TargetPredictor {
 public:
  explicit PathPredictor(std::shared_ptr<const TargetPath> path);
  void update(const Observation& measurement) override;
  Vec2 predict(double time) const override;
  std::unique_ptr<TargetPredictor> clone() const override;

  double measured_arc() const { return arc_; }
  double measured_speed() const { return speed_; }

 private:
  std::shared_ptr<const TargetPath> path_;
  double time_ = 0.0;
  double arc_ = 0.0;
  double speed_ = 0.0;
};

// Without a known path: straight-line dead reckoning from the last measurement, kept inside
// the region (a target does not leave it).
class DeadReckoningPredictor final : public TargetPredictor {
 public:
  explicit DeadReckoningPredictor(const RegionSpec& region);
  void update(const Observation& measurement) override;
  Vec2 predict(double time) const override;
  std::unique_ptr<TargetPredictor> clone() const override;

 private:
  RegionSpec region_;
  Observation last_;
};

}  // namespace uavcov
