#pragma once
// An axis-aligned ellipsoid as a Bullet convex shape with its exact support function, so Bullet's
// GJK/EPA computes ellipsoid-ellipsoid distances without a polyhedral approximation. (Bullet's own
// scaled btMultiSphereShape maps a direction to a surface point that is not the support point, and
// btSphereShape cannot be scaled non-uniformly.) Requires Bullet's double-precision build.

#include <BulletCollision/CollisionShapes/btConvexInternalShape.h>

namespace rattle_planner {

class EllipsoidShape final : public btConvexInternalShape {
 public:
  // `semi_axes` along the shape's local x, y, z [m], all > 0. The collision margin is zero.
  explicit EllipsoidShape(const btVector3& semi_axes);

  // Support point: argmax over the surface of dot(s, dir) = a^2 .* d / |a .* d|.
  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out, int n) const override;
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override;
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override;
  const char* getName() const override { return "RattleEllipsoid"; }

  // Semi-axes [m].
  const btVector3& semi_axes() const { return semi_axes_; }

 private:
  btVector3 semi_axes_;
  btVector3 semi_axes_sq_;
};

}  // namespace rattle_planner
