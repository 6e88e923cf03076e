// The Box2D world behind terraclean::sim::Simulator.
//
// Modelling choices (see simulator.hpp for the contract):
// - Top-down world with zero gravity. Every object is a dynamic body held to
//   a static ground body by a b2FrictionJoint: maxForce = mu m g, and
//   maxTorque = mu m g rho, where rho is the mean distance of the body's area
//   from its centre (2/3 r for a disc; for a box computed by a midpoint rule),
//   i.e. the torque of uniformly spread Coulomb friction while spinning in
//   place. A sliding body decelerates at mu g and comes exactly to rest.
// - Contact friction between bodies is physics.object_friction on every
//   fixture (Box2D mixes sqrt(fa fb), which gives the same value back);
//   restitution 0.
// - The robot is a dynamic box of its footprint with mass robot.mass and no
//   friction joint: its wheels are its floor contact. Before each
//   b2World::Step its velocity is overwritten from the motor speeds: forward
//   speed along the heading, zero lateral speed (ideal wheel grip), turn rate
//   from the wheels. During the step contacts push objects and may slow the
//   robot by their impulse, but the next step restores the motors' velocity,
//   so the robot behaves as a body much stiffer than the objects (motors of
//   unbounded torque) while objects are still pushed physically.
// - Removal and the robot's "outside" test use exact geometry in double: a
//   disc or rectangle is outside when it shares no interior point with the
//   closed territory (touching counts as outside).

#include "terraclean/sim/simulator.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "box2d_timer.hpp"
#include "motor_model.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/separation.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::sim {

namespace {

constexpr double kGravity = 9.81;  // [m/s^2]

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Vec2 to_vec(const b2Vec2& v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

/// Mean distance of the points of a w x h rectangle from its centre [m]:
/// the lever arm of uniformly spread floor friction on a spinning box.
double mean_radius_of_rectangle(double w, double h) {
  constexpr int n = 32;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / n - 0.5;
    for (int j = 0; j < n; ++j) {
      const double y = (static_cast<double>(j) + 0.5) / n - 0.5;
      sum += std::hypot(x * w, y * h);
    }
  }
  return sum / (n * n);
}

}  // namespace

class Simulator::World : public b2ContactListener {
 public:
  World(const scenario::Scenario& scenario, const SimOptions& options);

  void BeginContact(b2Contact* contact) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if ((a == robot_body && b != ground) || (b == robot_body && a != ground)) {
      ++collisions;
    }
  }

  void step(const WheelCommand& command);
  void update_states();
  geometry::OrientedRect footprint() const;

  scenario::Scenario scenario;
  SimOptions options;
  b2World world{b2Vec2{0.0f, 0.0f}};
  b2Body* ground = nullptr;
  b2Body* robot_body = nullptr;
  std::vector<b2Body*> object_bodies;
  std::vector<ObjectState> objects;
  std::size_t removed = 0;
  scenario::Rng rng;
  WheelCommand motors;
  scenario::Pose odometry;
  std::uint64_t steps = 0;
  bool robot_outside = false;
  double time_outside = 0.0;
  double stretch_outside = 0.0;
  double longest_outside = 0.0;
  std::size_t collisions = 0;
};

Simulator::World::World(const scenario::Scenario& s, const SimOptions& o)
    : scenario(s), options(o), rng(o.seed), odometry(s.robot.pose) {
  detail::keep_box2d_timer();
  if (!(scenario.physics.time_step > 0.0)) {
    throw std::invalid_argument("Simulator: physics.time_step must be > 0");
  }
  world.SetContactListener(this);
  // Nothing here is static but the fixture-less ground, and no body is a
  // bullet, so continuous collision (time of impact) has nothing to do:
  // skipping it saves its sub-stepping and profiling timers every step.
  world.SetContinuousPhysics(false);

  b2BodyDef ground_def;  // static, at the origin
  ground = world.CreateBody(&ground_def);

  const auto friction = static_cast<float>(scenario.physics.object_friction);
  const double mu_g = scenario.physics.floor_friction * kGravity;

  // The robot.
  const scenario::Robot& robot = scenario.robot;
  b2BodyDef robot_def;
  robot_def.type = b2_dynamicBody;
  robot_def.position = to_b2(robot.pose.position);
  robot_def.angle = static_cast<float>(robot.pose.heading);
  robot_def.allowSleep = false;
  robot_def.bullet = false;
  robot_body = world.CreateBody(&robot_def);
  b2PolygonShape robot_shape;
  robot_shape.SetAsBox(static_cast<float>(0.5 * robot.footprint.length),
                       static_cast<float>(0.5 * robot.footprint.width));
  b2FixtureDef robot_fixture;
  robot_fixture.shape = &robot_shape;
  robot_fixture.density =
      static_cast<float>(robot.mass / (robot.footprint.length * robot.footprint.width));
  robot_fixture.friction = friction;
  robot_fixture.restitution = 0.0f;
  robot_body->CreateFixture(&robot_fixture);

  // The objects.
  object_bodies.reserve(scenario.objects.size());
  objects.reserve(scenario.objects.size());
  for (const scenario::Object& object : scenario.objects) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(object.position);
    def.angle = object.shape == scenario::ObjectShape::box ? static_cast<float>(object.angle) : 0.0f;
    def.bullet = false;
    b2Body* body = world.CreateBody(&def);

    b2FixtureDef fixture;
    fixture.friction = friction;
    fixture.restitution = 0.0f;
    b2CircleShape circle;
    b2PolygonShape box;
    double lever = 0.0;  // mean distance of the footprint from the centre [m]
    if (object.shape == scenario::ObjectShape::box) {
      box.SetAsBox(static_cast<float>(0.5 * object.size.x()), static_cast<float>(0.5 * object.size.y()));
      fixture.shape = &box;
      fixture.density = static_cast<float>(object.mass / (object.size.x() * object.size.y()));
      lever = mean_radius_of_rectangle(object.size.x(), object.size.y());
    } else {
      circle.m_radius = static_cast<float>(object.radius);
      fixture.shape = &circle;
      fixture.density = static_cast<float>(object.mass / (std::numbers::pi * object.radius * object.radius));
      lever = 2.0 / 3.0 * object.radius;
    }
    body->CreateFixture(&fixture);

    b2FrictionJointDef joint;
    joint.Initialize(ground, body, body->GetWorldCenter());
    joint.maxForce = static_cast<float>(mu_g * object.mass);
    joint.maxTorque = static_cast<float>(mu_g * object.mass * lever);
    world.CreateJoint(&joint);

    object_bodies.push_back(body);
    ObjectState state;
    state.id = object.id;
    objects.push_back(state);
  }
  update_states();
  robot_outside = geometry::rect_outside(scenario.territory, footprint());
}

geometry::OrientedRect Simulator::World::footprint() const {
  return {to_vec(robot_body->GetPosition()), scenario.robot.footprint.length, scenario.robot.footprint.width,
          static_cast<double>(robot_body->GetAngle())};
}

void Simulator::World::update_states() {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const b2Body* body = object_bodies[i];
    objects[i].position = to_vec(body->GetPosition());
    objects[i].angle = static_cast<double>(body->GetAngle());
    objects[i].velocity = to_vec(body->GetLinearVelocity());
  }
}

void Simulator::World::step(const WheelCommand& command) {
  const scenario::Robot& robot = scenario.robot;
  const double dt = scenario.physics.time_step;

  // Motors.
  motors = detail::accelerate(robot, motors, detail::limit_command(robot, command), dt);
  const detail::Twist drive = detail::twist(robot, motors);

  // Odometry from the measured wheel speeds (two deviates drawn every step,
  // whatever the noise, so the random sequence does not depend on it).
  const double noise_left = detail::standard_normal(rng);
  const double noise_right = detail::standard_normal(rng);
  const WheelCommand measured{motors.left * (1.0 + options.odometry_noise * noise_left),
                              motors.right * (1.0 + options.odometry_noise * noise_right)};
  detail::integrate_unicycle(odometry, detail::twist(robot, measured), dt);

  // Drive the body: forward speed along the heading, no lateral slip.
  const float heading = robot_body->GetAngle();
  const auto v = static_cast<float>(drive.linear);
  robot_body->SetLinearVelocity(b2Vec2{v * std::cos(heading), v * std::sin(heading)});
  robot_body->SetAngularVelocity(static_cast<float>(drive.angular));

  world.Step(static_cast<float>(dt), options.velocity_iterations, options.position_iterations);
  ++steps;
  const double now = static_cast<double>(steps) * dt;

  update_states();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    ObjectState& state = objects[i];
    if (state.removed) {
      continue;
    }
    const scenario::Object& object = scenario.objects[i];
    const bool outside =
        object.shape == scenario::ObjectShape::box
            ? geometry::rect_outside(scenario.territory,
                           geometry::OrientedRect(state.position, object.size.x(), object.size.y(), state.angle))
            : scenario.territory.disc_outside(geometry::Disc{state.position, object.radius});
    if (outside) {
      state.removed = true;
      state.removed_at = now;
      ++removed;
    }
  }

  robot_outside = geometry::rect_outside(scenario.territory, footprint());
  if (robot_outside) {
    time_outside += dt;
    stretch_outside += dt;
    longest_outside = std::max(longest_outside, stretch_outside);
  } else {
    stretch_outside = 0.0;
  }
}

Simulator::Simulator(const scenario::Scenario& scenario, const SimOptions& options)
    : world_(std::make_unique<World>(scenario, options)) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

void Simulator::step(const WheelCommand& command) { world_->step(command); }

double Simulator::time() const { return static_cast<double>(world_->steps) * world_->scenario.physics.time_step; }
double Simulator::time_step() const { return world_->scenario.physics.time_step; }
const scenario::Scenario& Simulator::scenario() const { return world_->scenario; }

RobotState Simulator::robot() const {
  const b2Body* body = world_->robot_body;
  RobotState state;
  state.pose.position = to_vec(body->GetPosition());
  state.pose.heading = static_cast<double>(body->GetAngle());
  const Vec2 velocity = to_vec(body->GetLinearVelocity());
  state.linear_speed = velocity.dot(geometry::unit_vector(state.pose.heading));
  state.angular_speed = static_cast<double>(body->GetAngularVelocity());
  state.wheels = world_->motors;
  return state;
}

scenario::Pose Simulator::odometry() const { return world_->odometry; }
const std::vector<ObjectState>& Simulator::objects() const { return world_->objects; }
std::size_t Simulator::removed_count() const { return world_->removed; }
bool Simulator::robot_outside() const { return world_->robot_outside; }
double Simulator::time_outside() const { return world_->time_outside; }
double Simulator::longest_time_outside() const { return world_->longest_outside; }
std::size_t Simulator::collisions() const { return world_->collisions; }

std::vector<double> Simulator::state_vector() const {
  const World& w = *world_;
  std::vector<double> out;
  out.reserve(6 * (w.object_bodies.size() + 1) + 2 * w.objects.size() + 12);
  auto push_body = [&out](const b2Body* body) {
    out.push_back(static_cast<double>(body->GetPosition().x));
    out.push_back(static_cast<double>(body->GetPosition().y));
    out.push_back(static_cast<double>(body->GetAngle()));
    out.push_back(static_cast<double>(body->GetLinearVelocity().x));
    out.push_back(static_cast<double>(body->GetLinearVelocity().y));
    out.push_back(static_cast<double>(body->GetAngularVelocity()));
  };
  push_body(w.robot_body);
  for (const b2Body* body : w.object_bodies) {
    push_body(body);
  }
  for (const ObjectState& state : w.objects) {
    out.push_back(state.removed ? 1.0 : 0.0);
    out.push_back(state.removed_at);
  }
  out.push_back(w.motors.left);
  out.push_back(w.motors.right);
  out.push_back(w.odometry.position.x());
  out.push_back(w.odometry.position.y());
  out.push_back(w.odometry.heading);
  out.push_back(time());
  out.push_back(w.robot_outside ? 1.0 : 0.0);
  out.push_back(w.time_outside);
  out.push_back(w.stretch_outside);
  out.push_back(w.longest_outside);
  out.push_back(static_cast<double>(w.collisions));
  return out;
}

}  // namespace terraclean::sim
