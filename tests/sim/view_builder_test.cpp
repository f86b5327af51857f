#include "sim/view_builder.h"

#include <gtest/gtest.h>

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

World make_world(const std::string& scene = "") {
  return World(parse_scene(scene, "v.toml", robot()));
}

TEST(ViewBuilder, DrawsEveryShapeAndTheVisibleTaxels) {
  World w = make_world();
  ViewOptions o = ViewOptions::from_scene(parse_scene("", "v.toml", robot()));
  SceneView all = build_scene_view(w, o);
  EXPECT_EQ(all.shapes.size(), robot().shapes().size());
  EXPECT_EQ(all.taxels.size(), static_cast<std::size_t>(w.skin().total_taxels()));
  EXPECT_NEAR(all.floor_z, -robot().root_height(), 1e-12);

  o.visible_parts = {SkinPartId::LeftForearm};
  SceneView one = build_scene_view(w, o);
  EXPECT_EQ(one.taxels.size(), w.skin().find(SkinPartId::LeftForearm)->taxels.size());
  o.show_body = false;
  EXPECT_TRUE(build_scene_view(w, o).shapes.empty());
}

// The custom cone on every taxel (the default field is the 2015 code's on the triangle
// centres: its drawing is checked below).
TEST(ViewBuilder, SelectedTaxelIsHighlightedWithItsReceptiveField) {
  const std::string custom = "[pps]\nrf = \"custom\"\nfields = \"every_taxel\"\n";
  World w = make_world(custom);
  ViewOptions o = ViewOptions::from_scene(parse_scene(custom, "v.toml", robot()));
  const SkinPart& part = *w.skin().find(SkinPartId::LeftForearm);
  const Taxel& t = part.taxels[5];
  o.selected = {TaxelRef{part.id, t.slot}};
  o.show_receptive_fields = true;
  SceneView v = build_scene_view(w, o);
  int highlighted = 0;
  for (const auto& vt : v.taxels) highlighted += vt.highlighted;
  EXPECT_EQ(highlighted, 1);
  ASSERT_EQ(v.cones.size(), 1u);
  const Vec3 pos = w.taxel_position(part, t), nrm = w.taxel_normal(part, t);
  // The cone opens along the normal; the skin is where the drawn volume starts.
  EXPECT_TRUE(v.cones[0].axis.cast<double>().isApprox(nrm, 1e-6));
  const Vec3 skin_point = v.cones[0].apex.cast<double>() + v.cones[0].start * nrm;
  EXPECT_LT((skin_point - pos).norm(), 1e-5);
  EXPECT_NEAR(v.cones[0].length - v.cones[0].start, o.receptive_field.params.rf.extent, 1e-6);
  o.show_receptive_fields = false;
  EXPECT_TRUE(build_scene_view(w, o).cones.empty());
}

TEST(ViewBuilder, TheOriginalFieldIsDrawnAsItsCylinderUnderItsCone) {
  PpsParams p;
  p.rf.preset = RfPreset::Original;
  const ReceptiveField field(p);
  const Vec3 pos(0.1, -0.2, 0.3), n = Vec3(1, 2, 2).normalized();
  const std::vector<ViewCone> cones = receptive_field_cones(field, pos, n);
  ASSERT_EQ(cones.size(), 2u);
  // The radius a cone draws at height z above the skin (the apex along its axis).
  const auto radius = [&](const ViewCone& c, double z) {
    const Vec3 apex = c.apex.cast<double>();
    const double s = (pos + n * z - apex).dot(c.axis.cast<double>());
    return s * std::tan(double(c.half_angle));
  };
  const auto height = [&](const ViewCone& c, float along) {
    return (c.apex.cast<double>() + along * c.axis.cast<double>() - pos).dot(n);
  };
  // The cylinder: 2 bins high, its flat end on the skin, its radius that of the field.
  EXPECT_NEAR(height(cones[0], cones[0].length), 0.0, 1e-5);
  EXPECT_NEAR(height(cones[0], cones[0].start), 2 * p.d_bin_width(), 1e-5);
  EXPECT_NEAR(radius(cones[0], 0.0), field.radius_at(0.0), 1e-4);
  EXPECT_NEAR(radius(cones[0], 0.02), field.radius_at(0.02), 1e-4);
  // The cone from the taxel, 50 degrees from the normal, up to the end of the D range.
  EXPECT_NEAR(cones[1].half_angle, deg2rad(50.0), 1e-6);
  EXPECT_LT((cones[1].apex.cast<double>() - pos).norm(), 1e-6);
  EXPECT_NEAR(height(cones[1], cones[1].length), 0.2, 1e-5);
  EXPECT_NEAR(radius(cones[1], 0.1), field.radius_at(0.1), 1e-4);
}

TEST(ViewBuilder, ColoursFollowSkinGui) {
  const Vec4f idle = taxel_colour(0, 0), active = taxel_colour(1, 0),
              touched = taxel_colour(0.5, 200);
  EXPECT_NEAR(idle.x(), idle.y(), 0.05);          // grey
  EXPECT_GT(active.y(), active.x() + 0.5f);       // green
  EXPECT_GT(touched.x(), touched.y() + 0.5f);     // red wins over activation
  EXPECT_GT(taxel_colour(0.5, 0).y(), idle.y());  // partial activation: greener than idle
  EXPECT_LT(taxel_colour(0.5, 0).y(), active.y());
}

TEST(ViewBuilder, ColoursFollowWorldState) {
  World w = make_world();
  ViewOptions o = ViewOptions::from_scene(parse_scene("", "v.toml", robot()));
  o.visible_parts = {SkinPartId::Torso};
  const SkinPart& torso = *w.skin().find(SkinPartId::Torso);
  const std::size_t p = static_cast<std::size_t>(&torso - w.skin().parts().data());
  w.skin_state()[p].pressure[static_cast<std::size_t>(torso.taxels[0].slot)] = 255;
  SceneView v = build_scene_view(w, o);
  EXPECT_EQ(v.taxels[0].color, taxel_colour(0, 255));
  EXPECT_EQ(v.taxels[1].color, taxel_colour(0, 0));
}

TEST(ViewBuilder, PicksTheTaxelUnderTheRay) {
  World w = make_world();
  ViewOptions o = ViewOptions::from_scene(parse_scene("", "v.toml", robot()));
  const SkinPart& part = *w.skin().find(SkinPartId::RightForearm);
  const Taxel& t = part.taxels[17];
  const Vec3 p = w.taxel_position(part, t), n = w.taxel_normal(part, t);
  const Vec3 origin = p + 0.5 * n;
  const auto hit = pick_taxel(w, o, origin, -n);
  ASSERT_TRUE(hit);
  EXPECT_EQ(*hit, (TaxelRef{part.id, t.slot}));
  // From behind the skin (ray along the normal) the taxel faces away and is not picked.
  const auto behind = pick_taxel(w, o, p - 0.5 * n, n, 0.0005);
  EXPECT_FALSE(behind && *behind == (TaxelRef{part.id, t.slot}));
  // Hidden parts are not pickable.
  o.visible_parts.erase(part.id);
  const auto hidden = pick_taxel(w, o, origin, -n, 0.0005);
  EXPECT_FALSE(hidden && hidden->part == part.id);
}

}  // namespace
}  // namespace periskin
