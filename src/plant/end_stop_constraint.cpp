#include "end_stop_constraint.h"

#include <algorithm>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace cartpole {

namespace {

// Rows: 0 = the lower stop (pushes towards +x), 1 = the upper (towards -x).
constexpr int kRows = 2;
constexpr double kMaxImpulse = 1e12;  // [N s]: the stop never gives way

}  // namespace

EndStopConstraint::EndStopConstraint(btMultiBody* body, int link, double half_length, double restitution)
    : btMultiBodyConstraint(body, body, link, body->getLink(link).m_parent, kRows, true, MULTIBODY_CONSTRAINT_LIMIT),
      half_length_(half_length),
      restitution_(restitution) {
  m_maxAppliedImpulse = kMaxImpulse;
}

void EndStopConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int offset = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  jacobianA(0)[offset] = 1;   // d(gap_lower)/dt = +x_dot
  jacobianB(1)[offset] = -1;  // d(gap_upper)/dt = -x_dot
  m_numDofsFinalized = m_jacSizeBoth;
}

// Islands are built from colliders: the cart link must have one.
int EndStopConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* c = m_bodyA->getLink(m_linkA).m_collider;
  return c != nullptr ? c->getIslandTag() : -1;
}

int EndStopConstraint::getIslandIdB() const { return getIslandIdA(); }

void EndStopConstraint::reset() {
  touching_[0] = touching_[1] = false;
  impacts_ = 0;
  max_impact_speed_ = 0.0;
}

void EndStopConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                             const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const double x = m_bodyA->getJointPos(m_linkA);
  const double x_dot = m_bodyA->getJointVel(m_linkA);
  const double dt = info.m_timeStep;
  for (int row = 0; row < kRows; ++row) {
    const double gap = row == 0 ? x + half_length_ : half_length_ - x;
    const double approach = row == 0 ? -x_dot : x_dot;  // v_n
    if (gap - approach * dt >= 0.0 && gap >= 0.0) {
      touching_[row] = false;
      continue;
    }
    const bool impact = !touching_[row] && approach > kMinImpactSpeed;
    touching_[row] = true;

    btMultiBodySolverConstraint& r = rows.expandNonInitializing();
    r.m_orgConstraint = this;
    r.m_orgDofIndex = row;
    r.m_multiBodyA = m_bodyA;
    r.m_multiBodyB = m_bodyB;
    const btVector3 zero(0, 0, 0);
    const double gap_rate = fillMultiBodyConstraint(r, data, jacobianA(row), jacobianB(row), zero, zero, zero, zero,
                                                    0.0, info, 0.0, m_maxAppliedImpulse);
    // As btMultiBodyJointLimitConstraint does for a prismatic joint.
    const btVector3 axis = (row == 0 ? 1.0 : -1.0) *
                           quatRotate(m_bodyA->getLink(m_linkA).m_cachedWorldTransform.getRotation(),
                                      m_bodyA->getLink(m_linkA).m_axes[0].m_bottomVec);
    r.m_contactNormal1 = axis;
    r.m_contactNormal2 = -axis;
    r.m_relpos1CrossNormal.setZero();
    r.m_relpos2CrossNormal.setZero();

    double target_rate = kPushOut * std::max(0.0, -gap) / dt;
    if (impact) {
      target_rate = restitution_ * approach;
      ++impacts_;
      max_impact_speed_ = std::max(max_impact_speed_, approach);
    }
    r.m_rhs = (target_rate - gap_rate) * r.m_jacDiagABInv;
    r.m_rhsPenetration = 0.0;
  }
}

}  // namespace cartpole
