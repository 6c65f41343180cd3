#pragma once

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/swerve_kinematics.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// Stop, steer, then drive: while any wheel is more than 0.1 rad from its commanded steer every
// spin rate is zero, and the wheels hold their steer until all have stopped rolling; once
// aligned, each spin rate is scaled by the cosine of its wheel's remaining steering error.
// While wheels point different ways they share no instantaneous centre of rotation: a real
// robot (and ODE) stays locked by friction where the kinematic model would let them slip, and
// steering a rolling wheel scrubs it sideways.
WheelCommands AlignBeforeDriving(WheelCommands commands, const WheelStates& measured);

// Only the cosine scaling: every wheel drives at once, at its speed times the cosine of its
// remaining steering error (so a misaligned wheel pushes less sideways).
WheelCommands CompensateMisalignment(WheelCommands commands, const WheelStates& measured);

// That cosine for one wheel asked to steer to `asked_rad` and pointing at `measured_rad`: the
// part of its asked velocity along where it points (0 beyond a quarter turn).
double MisalignmentScale(double asked_rad, double measured_rad);

// Every wheel drives at once at its commanded speed (eq. A2), unless the wheels, pointing where
// they point now, disagree so much that their least-squares twist (K3) would move a contact
// point faster than the speed limit: a wheel dragged faster than it rolls by the others, which
// eq. K10 and K11 exclude and a tyre pays for in scrub. Then every speed is scaled by one factor
// until none does.
WheelCommands LimitDrag(const SwerveKinematics& kinematics, WheelCommands commands,
                        const WheelStates& measured);

// Eq. (K2) commands for V from the measured steer, through AlignBeforeDriving.
WheelCommands SteerThenDrive(const SwerveKinematics& kinematics, const Twist2& V,
                             const WheelStates& measured);

}  // namespace serl
