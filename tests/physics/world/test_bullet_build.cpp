// Debian ships float and double Bullet libraries; ours must be the double build, with the
// headers compiled to match (BT_USE_DOUBLE_PRECISION). A mismatch changes every struct's
// layout: these checks ask the library itself.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

TEST(BulletBuild, HeadersAreDoublePrecision) {
  EXPECT_TRUE(btIsDoublePrecision());
  EXPECT_EQ(sizeof(btScalar), sizeof(double));
  EXPECT_EQ(sizeof(btVector3), 4 * sizeof(double));
}

TEST(BulletBuild, LibraryAgreesOnLayout) {
  // btRigidBody::calculateSerializeBufferSize is compiled into libBulletDynamics and
  // returns the size of the serialised struct of the library's precision. (Linking alone
  // already checks part of it: the library's constructors take double, not float.)
  btDefaultMotionState motion;
  btBoxShape shape(btVector3(0.1, 0.2, 0.3));
  btRigidBody body(1.0, &motion, &shape, btVector3(1, 1, 1));
  EXPECT_EQ(body.calculateSerializeBufferSize(), static_cast<int>(sizeof(btRigidBodyDoubleData)));
}

TEST(BulletBuild, LibraryComputesWithOurVectors) {
  // An AABB computed inside the library from a transform and vectors built here.
  btBoxShape shape(btVector3(0.1, 0.2, 0.3));
  shape.setMargin(0.01);
  btTransform T(btQuaternion::getIdentity(), btVector3(1.0, 2.0, 3.0));
  btVector3 lo, hi;
  shape.getAabb(T, lo, hi);
  EXPECT_NEAR(lo.x(), 0.9, 1e-12);
  EXPECT_NEAR(lo.y(), 1.8, 1e-12);
  EXPECT_NEAR(lo.z(), 2.7, 1e-12);
  EXPECT_NEAR(hi.x(), 1.1, 1e-12);
  EXPECT_NEAR(hi.y(), 2.2, 1e-12);
  EXPECT_NEAR(hi.z(), 3.3, 1e-12);
}
