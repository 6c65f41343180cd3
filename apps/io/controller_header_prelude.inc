// Included by policy_export.cc as the text of a string: the exported header's helpers.
R"serl_prelude(// The kinematic model and the analytic law as serl::kinematics and serl::agents compute them
// (kinematics/README.md equations K1-K8, A1), in double.
inline double Clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
inline double Max(double a, double b) { return a < b ? b : a; }
inline double Wrap(double a) { return a - 2.0 * kPi * std::floor((a + kPi) / (2.0 * kPi)); }
struct Twist { double vx, vy, omega; };
struct Pose { double x, y, theta; };
inline Twist Scaled(const Twist& V, double f) { return {V.vx * f, V.vy * f, V.omega * f}; }
// K1 of a measured wheel: r phi' along steer + offset.
inline void MeasuredContact(int i, double steer, double spin, double* ux, double* uy) {
  const double direction = steer + kSteerOffset[i];
  const double speed = kRadius[i] * spin;
  *ux = speed * std::cos(direction);
  *uy = speed * std::sin(direction);
}
// K1 of a body twist at wheel i.
inline void TwistContact(const Twist& V, int i, double* x, double* y) {
  *x = V.vx - V.omega * kWheelY[i];
  *y = V.vy + V.omega * kWheelX[i];
}
// K3: the least-squares body twist of four wheels' readings (normal equations, closed form).
inline Twist BodyTwist(const double steer[4], const double spin[4]) {
  double sx = 0, sy = 0, srr = 0, bx = 0, by = 0, bw = 0;
  for (int i = 0; i < 4; ++i) {
    double ux, uy;
    MeasuredContact(i, steer[i], spin[i], &ux, &uy);
    sx += kWheelX[i];
    sy += kWheelY[i];
    srr += kWheelX[i] * kWheelX[i] + kWheelY[i] * kWheelY[i];
    bx += ux;
    by += uy;
    bw += kWheelX[i] * uy - kWheelY[i] * ux;
  }
  const double n = 4.0;
  const double omega = (n * bw + sy * bx - sx * by) / (n * srr - sx * sx - sy * sy);
  return {(bx + sy * omega) / n, (by - sx * omega) / n, omega};
}
inline double MaxWheelSpeed(const Twist& V) {
  double fastest = 0.0;
  for (int i = 0; i < 4; ++i) {
    double x, y;
    TwistContact(V, i, &x, &y);
    fastest = Max(fastest, std::sqrt(x * x + y * y));
  }
  return fastest;
}
// K4: one scale keeps every wheel within the speed limit.
inline Twist Desaturate(const Twist& V) {
  const double fastest = MaxWheelSpeed(V);
  return fastest <= kMaxWheelSpeed ? V : Scaled(V, kMaxWheelSpeed / fastest);
}
// K2 with the flip: a wheel turned more than pi/2 goes the short way and backwards.
inline void TwistCommands(const Twist& V, const double current_steer[4], WheelCommand out[4]) {
  for (int i = 0; i < 4; ++i) {
    double x, y;
    TwistContact(V, i, &x, &y);
    const double speed = std::sqrt(x * x + y * y);
    if (speed < 1e-9) {
      out[i] = {current_steer[i], 0.0};
      continue;
    }
    double steer = Wrap(std::atan2(y, x) - kSteerOffset[i]);
    double spin = speed / kRadius[i];
    if (std::fabs(Wrap(steer - current_steer[i])) > kPi / 2.0) {
      steer = Wrap(steer + kPi);
      spin = -spin;
    }
    out[i] = {steer, spin};
  }
}
// A1's cosine: the part of a wheel's asked velocity along where it points.
inline double MisalignmentScale(double asked, double measured) {
  return Max(0.0, std::cos(Wrap(asked - measured)));
}
inline void CompensateMisalignment(const double measured_steer[4], WheelCommand c[4]) {
  for (int i = 0; i < 4; ++i) c[i].spin_radps *= MisalignmentScale(c[i].steer_rad, measured_steer[i]);
}
// A2's wheels drive unscaled unless their least-squares twist, as they point now, would drag a
// contact point faster than the limit: then one factor scales every speed down to it.
inline void LimitDrag(const double measured_steer[4], WheelCommand c[4]) {
  double spin[4];
  for (int i = 0; i < 4; ++i) spin[i] = c[i].spin_radps;
  const double fastest = MaxWheelSpeed(BodyTwist(measured_steer, spin));
  if (fastest <= kMaxWheelSpeed) return;
  const double scale = kMaxWheelSpeed / fastest;
  for (int i = 0; i < 4; ++i) c[i].spin_radps *= scale;
}
inline Pose Between(const Pose& a, const Pose& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, Wrap(b.theta - a.theta)};
}
// K5: the exact SE(2) exponential of a twist held for dt.
inline Pose Integrate(const Pose& X, const Twist& V, double dt) {
  const double dtheta = V.omega * dt;
  double a, b;
  if (std::fabs(dtheta) < 1e-6) {
    a = 1.0 - dtheta * dtheta / 6.0;
    b = dtheta / 2.0;
  } else {
    a = std::sin(dtheta) / dtheta;
    b = (1.0 - std::cos(dtheta)) / dtheta;
  }
  const double dx = (a * V.vx - b * V.vy) * dt, dy = (b * V.vx + a * V.vy) * dt;
  const double c = std::cos(X.theta), s = std::sin(X.theta);
  return {X.x + c * dx - s * dy, X.y + s * dx + c * dy, Wrap(X.theta + dtheta)};
}
// K6: the ideal twist toward the goal, slowing down within the reference's distances.
inline Twist IdealTwist(const Pose& pose, const Pose& goal) {
  const Pose e = Between(pose, goal);
  const double distance = std::hypot(e.x, e.y);
  Twist V{0.0, 0.0, 0.0};
  if (distance > 0.0) {
    const double speed = kMaxWheelSpeed * (1.0 < distance / kSlowDownDistance ? 1.0 : distance / kSlowDownDistance);
    V.vx = speed * e.x / distance;
    V.vy = speed * e.y / distance;
  }
  V.omega = kMaxYawRate * Clamp(e.theta / kSlowDownAngle, -1.0, 1.0);
  return Desaturate(V);
}
// A1 (screw false) or A2 (screw true): the analytic law's commands.
inline void AnalyticCommands(const Pose& pose, const Pose& goal, const double measured_steer[4],
                             double kp, double ktheta, bool screw, WheelCommand out[4]) {
  const Pose e = Between(pose, goal);
  if (screw) {
    TwistCommands(Desaturate({kp * e.x, kp * e.y, ktheta * e.theta}), measured_steer, out);
    LimitDrag(measured_steer, out);
    return;
  }
  double vx = kp * e.x, vy = kp * e.y;
  const double speed = std::hypot(vx, vy);
  if (speed > kMaxWheelSpeed) {
    vx *= kMaxWheelSpeed / speed;
    vy *= kMaxWheelSpeed / speed;
  }
  const double omega = Clamp(ktheta * e.theta, -kMaxYawRate, kMaxYawRate);
  TwistCommands(Desaturate({vx, vy, omega}), measured_steer, out);
  CompensateMisalignment(measured_steer, out);
}
// The action's decoding (speed gain g) and its inverse.
inline void Decode(const double action[12], double g, const double measured_steer[4],
                   WheelCommand out[4]) {
  for (int i = 0; i < 4; ++i) {
    const double speed = Clamp(g * action[3 * i], -1.0, 1.0) * kMaxWheelSpeed;
    const double sin_b = Clamp(action[3 * i + 1], -1.0, 1.0);
    const double cos_b = Clamp(action[3 * i + 2], -1.0, 1.0);
    out[i].steer_rad = std::hypot(sin_b, cos_b) > 1e-6
                           ? Wrap(std::atan2(sin_b, cos_b) - kSteerOffset[i])
                           : measured_steer[i];
    out[i].spin_radps = speed / kRadius[i];
  }
}
inline void Encode(const WheelCommand c[4], double g, double action[12]) {
  for (int i = 0; i < 4; ++i) {
    const double direction = c[i].steer_rad + kSteerOffset[i];
    action[3 * i] = c[i].spin_radps * kRadius[i] / (kMaxWheelSpeed * g);
    action[3 * i + 1] = std::sin(direction);
    action[3 * i + 2] = std::cos(direction);
  }
}
)serl_prelude"
