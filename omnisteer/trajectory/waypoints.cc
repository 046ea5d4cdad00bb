#include "omnisteer/trajectory/waypoints.h"

#include <cmath>

namespace omnisteer {

std::vector<Waypoint> PolarToCartesian(const Waypoint& start,
                                       const std::vector<PolarPoint>& points) {
  std::vector<Waypoint> out;
  out.reserve(points.size() + 1);
  out.push_back(start);
  Vector2 p = start.position_W;
  for (const PolarPoint& q : points) {
    p = p + q.distance * UnitVector(q.direction);  // eq. 4.2
    Waypoint w;
    w.position_W = p;
    w.speed = q.speed;
    w.beta = q.beta;
    w.shape = q.shape;
    w.source = q.source;
    out.push_back(w);
  }
  return out;
}

}  // namespace omnisteer
