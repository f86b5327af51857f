// [SECTION] Bullet world      the world subclass that shows its predictive manifolds
// [SECTION] Bodies            link bodies and object bodies
// [SECTION] Impl              construction, robot, objects, stepping
// [SECTION] Contacts          the internal tick callback: Bullet contacts -> taxels
// [SECTION] PhysicsWorld      the public interface forwarding to Impl
#include "physics/physics_world.h"

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "physics/bullet_shapes.h"
#include "physics/contact_patch.h"

namespace periskin {

namespace {

// ---- [SECTION] Bullet world ---------------------------------------------------------------------
// CCD's speculative contacts live in manifolds that btDiscreteDynamicsWorld keeps in a
// protected list; their points need their own geometry (see collect_contacts).
class TouchWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  bool is_predictive(const btPersistentManifold* m) const {
    for (int i = 0; i < m_predictiveManifolds.size(); ++i)
      if (m_predictiveManifolds[i] == m) return true;
    return false;
  }
};

// Collision groups: the body collides with objects only (its links overlap each other),
// the floor with objects only, objects with everything.
constexpr int kRobotGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kFloorGroup = 1 << 8;

// btCollisionObject::getUserIndex() tells what a body is; getUserPointer() points to it.
enum BodyKind : int { kRobotBody = 1, kObjectBody = 2, kFloorBody = 3 };

// A contact point closer than this counts as touching even with no impulse (a
// gravity-free object resting against the skin).
constexpr double kTouchTolerance = 1e-4;  // m

// ---- [SECTION] Bodies ---------------------------------------------------------------------------
struct LinkBody {
  int link = -1;
  Iso3 body_in_link = Iso3::Identity();  // Bullet body frame in the link frame
  bool compound = false;
  std::vector<char> child_cover;  // per compound child (or the one shape): a skin cover?
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> body;
};

struct ObjectBody {
  int id = -1;
  ObjectSpec spec;  // pose and velocities as given at creation; gravity is kept current
  std::optional<Vec3> carried;
  double bounding_radius = 0, curvature_radius = 0;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> body;
};

Iso3 interpolate(const Iso3& a, const Iso3& b, double s) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Iso3 out = Iso3::Identity();
  out.linear() = qa.slerp(s, qb).normalized().toRotationMatrix();
  out.translation() = (1 - s) * a.translation() + s * b.translation();
  return out;
}

// Inertia of the toy (physics_object.h): two balls and a bar along x, mass shared by volume.
btVector3 toy_inertia(double mass, double size) {
  const double rb = 0.4 * size, d = 0.6 * size, rr = 0.15 * size, len = 1.2 * size;
  const double vb = 4.0 / 3.0 * kPi * rb * rb * rb, vr = kPi * rr * rr * len;
  const double mb = mass * vb / (2 * vb + vr), mr = mass - 2 * mb;
  const double ix = 2 * (0.4 * mb * rb * rb) + 0.5 * mr * rr * rr;
  const double iy = 2 * (0.4 * mb * rb * rb + mb * d * d) + mr * (3 * rr * rr + len * len) / 12;
  return btVector3(ix, iy, iy);
}

}  // namespace

// ---- [SECTION] Impl -----------------------------------------------------------------------------
struct PhysicsWorld::Impl {
  Impl(const RobotModel& robot, const SkinModel& skin, const PhysicsParams& p,
       std::span<const Iso3> poses);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void check_poses(std::span<const Iso3> poses) const;
  void set_skin(const SkinModel& skin);
  void move_bodies(const std::vector<Iso3>& poses, bool teleport);
  ObjectBody* find(int id);
  AddObjectResult add(const ObjectSpec& spec);
  void apply_gravity(ObjectBody& o, bool on);
  ObjectState state(const ObjectBody& o) const;
  void step(double dt);
  static void on_tick(btDynamicsWorld* world, btScalar time_step);
  void collect_contacts();

  PhysicsParams params;
  double floor_z = 0;
  std::vector<std::string> link_names;

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  TouchWorld world{&dispatcher, &broadphase, &solver, &configuration};

  std::vector<LinkBody> links;  // bodies, ascending link index
  std::unique_ptr<btCollisionShape> floor_shape;
  std::unique_ptr<btRigidBody> floor_body;
  std::vector<std::unique_ptr<ObjectBody>> objects;  // ascending id
  int next_id = 0;

  std::vector<Iso3> current, target;  // per link (all links of the robot)
  bool moving = false;

  // Taxel maps, indexed like SkinModel::parts(); per link: indices into parts.
  std::vector<PartTaxels> parts;
  std::vector<std::vector<int>> link_parts;

  std::uint64_t ticks = 0;
  std::vector<SkinContact> contacts;
  std::vector<std::vector<double>> pressures;
  std::vector<std::pair<int, int>> pressed_slots;  // (part, slot) set by the last step
  std::vector<int> removed;
};

PhysicsWorld::Impl::Impl(const RobotModel& robot, const SkinModel& skin, const PhysicsParams& p,
                         std::span<const Iso3> poses)
    : params(p) {
  params.validate();
  for (const LinkInfo& l : robot.links()) link_names.push_back(l.name);
  if (poses.empty()) {
    current = robot.link_poses(robot.home());
  } else {
    check_poses(poses);
    current.assign(poses.begin(), poses.end());
  }
  target = current;

  world.setGravity(to_bt(params.gravity));
  world.getSolverInfo().m_numIterations = params.solver_iterations;
  world.getDispatchInfo().m_useContinuous = params.ccd;
  world.setInternalTickCallback(&Impl::on_tick, this);

  // One kinematic body per link with shapes.
  std::map<int, std::vector<const BodyShape*>> by_link;
  for (const BodyShape& s : robot.shapes()) by_link[s.link].push_back(&s);
  links.reserve(by_link.size());
  for (const auto& [link, shapes] : by_link) {
    if (link < 0 || link >= static_cast<int>(link_names.size()))
      throw Error("body shape '" + shapes.front()->name + "' is on an unknown link",
                  SourceLocation("", 0, 0, "robot.shapes"));
    LinkBody lb;
    lb.link = link;
    btCollisionShape* root = nullptr;
    for (const BodyShape* s : shapes) {
      try {
        lb.shapes.push_back(make_primitive_shape(s->kind, s->size, params.collision_margin));
      } catch (const Error& e) {
        throw Error(e.message(), SourceLocation("", 0, 0, "robot.shapes." + s->name));
      }
      lb.child_cover.push_back(s->skin_cover ? 1 : 0);
    }
    if (shapes.size() == 1) {
      lb.body_in_link = shapes.front()->local;
      root = lb.shapes.front().get();
    } else {
      lb.compound = true;
      auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(shapes.size()));
      for (std::size_t i = 0; i < shapes.size(); ++i)
        compound->addChildShape(to_bt(shapes[i]->local), lb.shapes[i].get());
      root = compound.get();
      lb.shapes.push_back(std::move(compound));
    }
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, root, btVector3(0, 0, 0));
    info.m_friction = params.body_friction;
    info.m_restitution = params.body_restitution;
    lb.body = std::make_unique<btRigidBody>(info);
    lb.body->setCollisionFlags(lb.body->getCollisionFlags() |
                               btCollisionObject::CF_KINEMATIC_OBJECT);
    lb.body->setActivationState(DISABLE_DEACTIVATION);
    lb.body->setUserIndex(kRobotBody);
    const btTransform t = to_bt(current[static_cast<std::size_t>(link)] * lb.body_in_link);
    lb.body->setWorldTransform(t);
    lb.body->setInterpolationWorldTransform(t);
    links.push_back(std::move(lb));
  }
  for (LinkBody& lb : links) {
    lb.body->setUserPointer(&lb);
    world.addRigidBody(lb.body.get(), kRobotGroup, kObjectGroup);
  }

  floor_z = -robot.root_height();
  if (params.floor) {
    floor_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), floor_z);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, floor_shape.get(),
                                                  btVector3(0, 0, 0));
    info.m_friction = params.floor_friction;
    info.m_restitution = params.floor_restitution;
    floor_body = std::make_unique<btRigidBody>(info);
    floor_body->setUserIndex(kFloorBody);
    world.addRigidBody(floor_body.get(), kFloorGroup, kObjectGroup);
  }
  set_skin(skin);
}

PhysicsWorld::Impl::~Impl() {
  // Bullet's world touches its bodies when it dies: take them out first.
  for (auto& o : objects) world.removeRigidBody(o->body.get());
  for (LinkBody& lb : links) world.removeRigidBody(lb.body.get());
  if (floor_body) world.removeRigidBody(floor_body.get());
}

void PhysicsWorld::Impl::check_poses(std::span<const Iso3> poses) const {
  if (poses.size() != link_names.size())
    throw Error("expected " + std::to_string(link_names.size()) + " link poses, got " +
                    std::to_string(poses.size()),
                SourceLocation("", 0, 0, "link_poses"));
  for (std::size_t i = 0; i < poses.size(); ++i)
    validate_pose(poses[i], "link_poses[" + std::to_string(i) + "] (" + link_names[i] + ")");
}

void PhysicsWorld::Impl::set_skin(const SkinModel& skin) {
  std::vector<PartTaxels> new_parts;
  std::vector<std::vector<int>> new_link_parts(link_names.size());
  for (std::size_t p = 0; p < skin.parts().size(); ++p) {
    const SkinPart& part = skin.parts()[p];
    const auto it = std::find(link_names.begin(), link_names.end(), part.link);
    if (it == link_names.end())
      throw Error("skin part '" + part.name + "' is mounted on unknown link '" + part.link + "'",
                  SourceLocation("", 0, 0, "skin." + part.name + ".link"));
    new_link_parts[static_cast<std::size_t>(it - link_names.begin())].push_back(
        static_cast<int>(p));
    new_parts.emplace_back(part);
  }
  parts = std::move(new_parts);
  link_parts = std::move(new_link_parts);
  pressed_slots.clear();
  pressures.assign(parts.size(), {});
  for (std::size_t p = 0; p < parts.size(); ++p)
    pressures[p].assign(static_cast<std::size_t>(std::max(0, parts[p].num_slots())), 0.0);
}

void PhysicsWorld::Impl::move_bodies(const std::vector<Iso3>& poses, bool teleport) {
  for (LinkBody& lb : links) {
    const btTransform t = to_bt(poses[static_cast<std::size_t>(lb.link)] * lb.body_in_link);
    lb.body->setWorldTransform(t);
    if (teleport) {
      lb.body->setInterpolationWorldTransform(t);
      lb.body->setLinearVelocity(btVector3(0, 0, 0));
      lb.body->setAngularVelocity(btVector3(0, 0, 0));
      lb.body->setInterpolationLinearVelocity(btVector3(0, 0, 0));
      lb.body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    }
  }
}

ObjectBody* PhysicsWorld::Impl::find(int id) {
  const auto it =
      std::lower_bound(objects.begin(), objects.end(), id,
                       [](const std::unique_ptr<ObjectBody>& o, int i) { return o->id < i; });
  return it != objects.end() && (*it)->id == id ? it->get() : nullptr;
}

AddObjectResult PhysicsWorld::Impl::add(const ObjectSpec& spec) {
  validate_object_spec(spec);
  if (spec.pose.translation().norm() > params.world_radius)
    throw Error("is outside the world (farther than physics.world_radius = " +
                    std::to_string(params.world_radius) + " m from the root)",
                SourceLocation("", 0, 0, "object.pose"));
  if (static_cast<int>(objects.size()) >= params.max_objects) {
    AddObjectResult refused;
    refused.refusal =
        "object not added: " + std::to_string(objects.size()) +
        " objects already, the cap (physics.max_objects = " + std::to_string(params.max_objects) +
        "); remove or clear objects first";
    return refused;
  }

  auto o = std::make_unique<ObjectBody>();
  o->id = next_id;
  o->spec = spec;
  o->bounding_radius = object_bounding_radius(spec.shape, spec.size);
  o->curvature_radius = object_curvature_radius(spec.shape, spec.size);
  const std::vector<ObjectPrimitive> prims = object_primitives(spec.shape, spec.size);
  const double margin = std::min(params.collision_margin, 0.05 * spec.size);
  for (const ObjectPrimitive& p : prims)
    o->shapes.push_back(make_primitive_shape(p.kind, p.size, margin));
  btCollisionShape* root = o->shapes.front().get();
  if (prims.size() > 1 || !prims.front().local.isApprox(Iso3::Identity())) {
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(prims.size()));
    for (std::size_t i = 0; i < prims.size(); ++i)
      compound->addChildShape(to_bt(prims[i].local), o->shapes[i].get());
    root = compound.get();
    o->shapes.push_back(std::move(compound));
  }
  btVector3 inertia(0, 0, 0);
  if (spec.shape == ObjectShape::Toy)
    inertia = toy_inertia(spec.mass, spec.size);
  else
    root->calculateLocalInertia(spec.mass, inertia);

  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, root, inertia);
  info.m_friction = spec.friction;
  info.m_restitution = spec.restitution;
  info.m_rollingFriction = spec.rolling_friction;
  info.m_spinningFriction = spec.rolling_friction;
  info.m_angularDamping = 0.02;  // lets toys and cubes settle instead of rocking forever
  o->body = std::make_unique<btRigidBody>(info);
  const btTransform t = to_bt(spec.pose);
  o->body->setWorldTransform(t);
  o->body->setInterpolationWorldTransform(t);
  o->body->setLinearVelocity(to_bt(spec.linear_velocity));
  o->body->setAngularVelocity(to_bt(spec.angular_velocity));
  if (params.ccd) {
    // CCD when a tick moves the object more than half the radius of its touching surface
    // (5 m/s for a 1 cm ball); Bullet then sweeps a sphere that fits inside it.
    o->body->setCcdMotionThreshold(0.5 * o->curvature_radius);
    o->body->setCcdSweptSphereRadius(0.9 * object_inner_radius(spec.shape, spec.size));
  }
  if (!spec.gravity) o->body->setFlags(o->body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  o->body->setUserIndex(kObjectBody);
  o->body->setUserPointer(o.get());
  world.addRigidBody(o->body.get(), kObjectGroup, kRobotGroup | kObjectGroup | kFloorGroup);
  apply_gravity(*o, spec.gravity);

  AddObjectResult result;
  result.id = next_id++;
  objects.push_back(std::move(o));
  return result;
}

void PhysicsWorld::Impl::apply_gravity(ObjectBody& o, bool on) {
  btRigidBody& b = *o.body;
  if (on) {
    b.setFlags(b.getFlags() & ~BT_DISABLE_WORLD_GRAVITY);
    b.setGravity(to_bt(params.gravity));
  } else {
    b.setFlags(b.getFlags() | BT_DISABLE_WORLD_GRAVITY);
    b.setGravity(btVector3(0, 0, 0));
  }
  b.activate(true);
}

ObjectState PhysicsWorld::Impl::state(const ObjectBody& o) const {
  ObjectState s;
  s.id = o.id;
  s.shape = o.spec.shape;
  s.size = o.spec.size;
  s.mass = o.spec.mass;
  s.bounding_radius = o.bounding_radius;
  s.color = o.spec.color;
  s.pose = to_eigen(o.body->getWorldTransform());
  s.linear_velocity = to_eigen(o.body->getLinearVelocity());
  s.angular_velocity = to_eigen(o.body->getAngularVelocity());
  s.gravity = o.spec.gravity;
  s.carried_velocity = o.carried;
  s.sleeping = o.body->getActivationState() == ISLAND_SLEEPING;
  return s;
}

void PhysicsWorld::Impl::step(double dt) {
  const double n_real = dt / kTimeStep;
  const double n_round = std::round(n_real);
  if (!std::isfinite(dt) || n_round < 1 || n_round > 10000 || std::abs(n_real - n_round) > 1e-6)
    throw Error("dt = " + std::to_string(dt) +
                    " s is not a positive whole number of 1 ms ticks (at most 10 s)",
                SourceLocation("", 0, 0, "physics.dt"));
  const int n = static_cast<int>(n_round);

  contacts.clear();
  removed.clear();
  for (const auto& [part, slot] : pressed_slots)
    pressures[static_cast<std::size_t>(part)][static_cast<std::size_t>(slot)] = 0.0;
  pressed_slots.clear();

  std::vector<Iso3> poses;
  for (int k = 1; k <= n; ++k) {
    if (moving) {
      if (k == n) {
        move_bodies(target, false);
      } else {
        const double s = static_cast<double>(k) / n;
        poses.resize(current.size());
        for (std::size_t i = 0; i < current.size(); ++i)
          poses[i] = interpolate(current[i], target[i], s);
        move_bodies(poses, false);
      }
    }  // else the bodies stay where they are: Bullet derives zero velocity
    for (auto& o : objects) {
      if (!o->carried) continue;
      o->body->activate(true);
      o->body->setLinearVelocity(to_bt(*o->carried));
      o->body->setAngularVelocity(btVector3(0, 0, 0));
    }
    ++ticks;
    world.stepSimulation(kTimeStep, 1, kTimeStep);
  }
  if (moving) current = target;
  moving = false;

  for (std::size_t i = 0; i < objects.size();) {
    // Also catches a state that became NaN (never handed on to the renderer or the PPS).
    const btRigidBody& b = *objects[i]->body;
    const double reach = to_eigen(b.getWorldTransform().getOrigin()).norm();
    const bool finite =
        all_finite(to_eigen(b.getLinearVelocity())) && all_finite(to_eigen(b.getAngularVelocity()));
    if (!(reach <= params.world_radius) || !finite) {
      removed.push_back(objects[i]->id);
      world.removeRigidBody(objects[i]->body.get());
      objects.erase(objects.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  std::stable_sort(contacts.begin(), contacts.end(),
                   [](const SkinContact& a, const SkinContact& b) {
                     if (a.tick != b.tick) return a.tick < b.tick;
                     if (a.object != b.object) return a.object < b.object;
                     if (a.link != b.link) return a.link < b.link;
                     return a.part.value_or(SkinPartId{0}) < b.part.value_or(SkinPartId{0});
                   });
}

// ---- [SECTION] Contacts -------------------------------------------------------------------------
void PhysicsWorld::Impl::on_tick(btDynamicsWorld* w, btScalar /*time_step*/) {
  static_cast<Impl*>(w->getWorldUserInfo())->collect_contacts();
}

namespace {

// The touching points of one object on one link during one tick.
struct PairTouch {
  const ObjectBody* object = nullptr;
  const LinkBody* link = nullptr;
  double impulse = 0;
  Vec3 weighted_point = Vec3::Zero();  // sum of impulse * point (world)
  Vec3 point_sum = Vec3::Zero();       // sum of points (world), when there is no impulse
  Vec3 normal_sum = Vec3::Zero();      // world
  int count = 0;
  double penetration = 0;
  std::vector<PatchPoint> patch;  // points on skin covers, link frame
};

}  // namespace

void PhysicsWorld::Impl::collect_contacts() {
  std::vector<PairTouch> touches;
  const int num = dispatcher.getNumManifolds();
  for (int i = 0; i < num; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) continue;
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const bool robot_is_a = a->getUserIndex() == kRobotBody && b->getUserIndex() == kObjectBody;
    const bool robot_is_b = b->getUserIndex() == kRobotBody && a->getUserIndex() == kObjectBody;
    if (!robot_is_a && !robot_is_b) continue;
    const btCollisionObject* robot_obj = robot_is_a ? a : b;
    const btCollisionObject* object_obj = robot_is_a ? b : a;
    const auto* lb = static_cast<const LinkBody*>(robot_obj->getUserPointer());
    const auto* ob = static_cast<const ObjectBody*>(object_obj->getUserPointer());
    const bool predictive = world.is_predictive(m);
    const btTransform& body_t = robot_obj->getWorldTransform();

    PairTouch* touch = nullptr;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& pt = m->getContactPoint(j);
      const double impulse = std::max(0.0, static_cast<double>(pt.getAppliedImpulse()));
      const double distance = pt.getDistance();
      const bool touching = impulse > 0 || (!predictive && distance <= kTouchTolerance);
      if (!touching) continue;

      // Normal out of the body, and the touching point on the body in its body frame.
      const btVector3 n_world = robot_is_a ? -pt.m_normalWorldOnB : pt.m_normalWorldOnB;
      btVector3 local = robot_is_a ? pt.m_localPointA : pt.m_localPointB;
      int child = robot_is_a ? pt.m_index0 : pt.m_index1;
      if (predictive) {
        // A speculative CCD contact stores the swept sphere's centre at impact.
        const btVector3 centre = body_t.invXform(pt.m_positionWorldOnB);
        const btVector3 n_body = body_t.getBasis().transpose() * n_world;
        local = centre - n_body * object_obj->getCcdSweptSphereRadius();
        child = -1;
      }
      const btVector3 p_world = body_t * local;

      if (!touch) {
        const auto it = std::find_if(touches.begin(), touches.end(), [&](const PairTouch& t) {
          return t.object == ob && t.link == lb;
        });
        if (it != touches.end()) {
          touch = &*it;
        } else {
          PairTouch fresh;
          fresh.object = ob;
          fresh.link = lb;
          touches.push_back(std::move(fresh));
          touch = &touches.back();
        }
      }
      touch->impulse += impulse;
      touch->weighted_point += impulse * to_eigen(p_world);
      touch->point_sum += to_eigen(p_world);
      touch->normal_sum += to_eigen(n_world);
      touch->count += 1;
      touch->penetration = std::max(touch->penetration, predictive ? 0.0 : -distance);

      // Only points on skin covers press taxels (geometry decides when Bullet does not
      // say which child was touched: the taxels lie on the covers only).
      bool on_cover = true;
      if (!lb->compound)
        on_cover = lb->child_cover.front() != 0;
      else if (child >= 0 && child < static_cast<int>(lb->child_cover.size()))
        on_cover = lb->child_cover[static_cast<std::size_t>(child)] != 0;
      if (!on_cover) continue;
      const Vec3 n_body = to_eigen(body_t.getBasis().transpose() * n_world);
      touch->patch.push_back(
          {lb->body_in_link * to_eigen(local), (lb->body_in_link.linear() * n_body).normalized()});
    }
  }

  for (PairTouch& t : touches) {
    SkinContact c;
    c.object = t.object->id;
    c.link = t.link->link;
    c.tick = ticks;
    c.point = t.impulse > 0 ? Vec3(t.weighted_point / t.impulse) : Vec3(t.point_sum / t.count);
    c.normal = t.normal_sum.norm() > 0 ? Vec3(t.normal_sum.normalized()) : Vec3::UnitZ();
    c.impulse = t.impulse;
    c.force = t.impulse / kTimeStep;
    c.penetration = t.penetration;
    c.patch_radius = contact_patch_radius(params, t.object->curvature_radius, t.penetration);
    const std::vector<int>& on_link = link_parts[static_cast<std::size_t>(t.link->link)];
    if (on_link.empty()) {
      contacts.push_back(std::move(c));
      continue;
    }
    const double centre = patch_centre_pressure(params, c.force);
    for (const int p : on_link) {
      SkinContact pc = c;
      const PartTaxels& part = parts[static_cast<std::size_t>(p)];
      pc.part = part.id();
      std::vector<TaxelPress> pressed;
      part.press(t.patch, c.patch_radius, centre, pressed);
      std::vector<double>& values = pressures[static_cast<std::size_t>(p)];
      for (const TaxelPress& tp : pressed) {
        pc.slots.push_back(tp.slot);
        pc.pressures.push_back(tp.pressure);
        if (tp.slot >= 0 && tp.slot < static_cast<int>(values.size())) {
          double& v = values[static_cast<std::size_t>(tp.slot)];
          if (v == 0) pressed_slots.emplace_back(p, tp.slot);
          v = std::max(v, tp.pressure);
        }
      }
      contacts.push_back(std::move(pc));
    }
  }
}

// ---- [SECTION] PhysicsWorld ---------------------------------------------------------------------
PhysicsWorld::PhysicsWorld(const RobotModel& robot, const SkinModel& skin,
                           const PhysicsParams& params, std::span<const Iso3> link_poses)
    : impl_(std::make_unique<Impl>(robot, skin, params, link_poses)) {}
PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

const PhysicsParams& PhysicsWorld::params() const {
  return impl_->params;
}
void PhysicsWorld::set_skin(const SkinModel& skin) {
  impl_->set_skin(skin);
}
double PhysicsWorld::floor_z() const {
  return impl_->floor_z;
}

void PhysicsWorld::set_robot_pose(std::span<const Iso3> link_poses) {
  impl_->check_poses(link_poses);
  impl_->target.assign(link_poses.begin(), link_poses.end());
  impl_->moving = true;
}

void PhysicsWorld::place_robot(std::span<const Iso3> link_poses) {
  impl_->check_poses(link_poses);
  impl_->current.assign(link_poses.begin(), link_poses.end());
  impl_->target = impl_->current;
  impl_->moving = false;
  impl_->move_bodies(impl_->current, true);
}

const std::vector<Iso3>& PhysicsWorld::robot_pose() const {
  return impl_->current;
}
int PhysicsWorld::num_robot_bodies() const {
  return static_cast<int>(impl_->links.size());
}

AddObjectResult PhysicsWorld::add_object(const ObjectSpec& spec) {
  return impl_->add(spec);
}

bool PhysicsWorld::remove_object(int id) {
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  impl_->world.removeRigidBody(o->body.get());
  auto& objs = impl_->objects;
  objs.erase(std::find_if(objs.begin(), objs.end(), [&](const auto& p) { return p.get() == o; }));
  return true;
}

void PhysicsWorld::clear_objects() {
  for (auto& o : impl_->objects) impl_->world.removeRigidBody(o->body.get());
  impl_->objects.clear();
}

int PhysicsWorld::num_objects() const {
  return static_cast<int>(impl_->objects.size());
}

std::vector<ObjectState> PhysicsWorld::objects() const {
  std::vector<ObjectState> out;
  objects(out);
  return out;
}

void PhysicsWorld::objects(std::vector<ObjectState>& out) const {
  out.clear();
  out.reserve(impl_->objects.size());
  for (const auto& o : impl_->objects) out.push_back(impl_->state(*o));
}

std::optional<ObjectState> PhysicsWorld::object(int id) const {
  const ObjectBody* o = impl_->find(id);
  if (!o) return std::nullopt;
  return impl_->state(*o);
}

bool PhysicsWorld::set_object_pose(int id, const Iso3& pose) {
  validate_pose(pose, "object.pose");
  if (pose.translation().norm() > impl_->params.world_radius)
    throw Error("is outside the world (farther than physics.world_radius)",
                SourceLocation("", 0, 0, "object.pose"));
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  const btTransform t = to_bt(pose);
  o->body->setWorldTransform(t);
  o->body->setInterpolationWorldTransform(t);
  o->body->activate(true);
  return true;
}

bool PhysicsWorld::set_object_velocity(int id, const Vec3& linear, const Vec3& angular) {
  validate_velocity(linear, kMaxObjectSpeed, "object.linear_velocity");
  validate_velocity(angular, kMaxObjectSpin, "object.angular_velocity");
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  o->body->setLinearVelocity(to_bt(linear));
  o->body->setAngularVelocity(to_bt(angular));
  o->body->activate(true);
  return true;
}

bool PhysicsWorld::set_object_gravity(int id, bool on) {
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  o->spec.gravity = on;
  if (!o->carried) impl_->apply_gravity(*o, on);
  return true;
}

bool PhysicsWorld::carry_object(int id, const Vec3& velocity) {
  validate_velocity(velocity, kMaxObjectSpeed, "object.carried_velocity");
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  o->carried = velocity;
  impl_->apply_gravity(*o, false);
  o->body->forceActivationState(DISABLE_DEACTIVATION);
  o->body->setLinearVelocity(to_bt(velocity));
  o->body->setAngularVelocity(btVector3(0, 0, 0));
  return true;
}

bool PhysicsWorld::release_object(int id) {
  ObjectBody* o = impl_->find(id);
  if (!o) return false;
  o->carried.reset();
  o->body->forceActivationState(ACTIVE_TAG);
  impl_->apply_gravity(*o, o->spec.gravity);
  return true;
}

void PhysicsWorld::step(double dt) {
  impl_->step(dt);
}
std::uint64_t PhysicsWorld::ticks() const {
  return impl_->ticks;
}
double PhysicsWorld::time() const {
  return static_cast<double>(impl_->ticks) * kTimeStep;
}
const std::vector<SkinContact>& PhysicsWorld::contacts() const {
  return impl_->contacts;
}
const std::vector<std::vector<double>>& PhysicsWorld::pressures() const {
  return impl_->pressures;
}
const std::vector<int>& PhysicsWorld::removed_objects() const {
  return impl_->removed;
}

}  // namespace periskin
