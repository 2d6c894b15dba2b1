#include "rattle_planner/ellipsoid_shape.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>

namespace rattle_planner {

EllipsoidShape::EllipsoidShape(const btVector3& semi_axes)
    : semi_axes_(semi_axes), semi_axes_sq_(semi_axes * semi_axes) {
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  setMargin(0.0);
}

btVector3 EllipsoidShape::localGetSupportingVertexWithoutMargin(const btVector3& dir) const {
  const btVector3 scaled = semi_axes_ * dir;
  const btScalar n = scaled.length();
  if (n < btScalar(1e-300)) return btVector3(semi_axes_.x(), 0, 0);
  return semi_axes_sq_ * dir / n;
}

void EllipsoidShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out,
                                                                       int n) const {
  for (int i = 0; i < n; ++i) out[i] = localGetSupportingVertexWithoutMargin(dirs[i]);
}

void EllipsoidShape::calculateLocalInertia(btScalar mass, btVector3& inertia) const {
  const btVector3& a = semi_axes_sq_;
  inertia.setValue(mass / 5 * (a.y() + a.z()), mass / 5 * (a.x() + a.z()), mass / 5 * (a.x() + a.y()));
}

void EllipsoidShape::getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const {
  // Half extent along world axis i of a rotated ellipsoid: sqrt(sum_j (R_ij a_j)^2).
  const btMatrix3x3& r = t.getBasis();
  btVector3 half;
  for (int i = 0; i < 3; ++i) {
    const btVector3 row = r.getRow(i) * semi_axes_;
    half[i] = row.length();
  }
  aabb_min = t.getOrigin() - half;
  aabb_max = t.getOrigin() + half;
}

}  // namespace rattle_planner
