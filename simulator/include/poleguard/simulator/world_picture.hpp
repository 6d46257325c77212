#pragma once
// The top-down picture of a world: walls and boxes (grey; passable ones outlined, specular ones
// violet), cylinders, people and movers with their paths; over it a trajectory (blue, from the green
// start to the blue end) and red crosses where it collided. Without a trajectory, the start pose.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "poleguard/simulator/simulation.hpp"

namespace poleguard {

cv::Mat topDownPicture(const World& world, const RobotParams& robot, const std::vector<Eigen::Vector2d>& trajectory,
                       const std::vector<Eigen::Vector2d>& collisions, const std::string& title);

}  // namespace poleguard
