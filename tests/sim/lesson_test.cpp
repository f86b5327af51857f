// Lesson files: what a lesson is made of, the checks' little language, and the
// errors a malformed file gets (file:line:col and the field, like scenes).
#include "sim/lesson.h"

#include <gtest/gtest.h>

#include "core/resources.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

constexpr const char* kMinimal = R"([lesson]
title = "T"
[[steps]]
title = "S"
text = "One sentence. Two sentences."
task = "Do it."
check = "selected >= 1"
)";

std::string error_of(const std::string& text) {
  try {
    parse_lesson(text, "bad.toml", robot());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LessonTest, AMinimalLessonIsAScenePlusSteps) {
  const Lesson l = parse_lesson(std::string(kMinimal) + "[scene]\nseed = 9\n", "01-min.toml",
                                robot());
  EXPECT_EQ(l.id, "01-min");
  EXPECT_EQ(l.title, "T");
  EXPECT_EQ(l.scene.seed, 9u);
  ASSERT_EQ(l.steps.size(), 1u);
  ASSERT_EQ(l.steps[0].check.clauses().size(), 1u);
  EXPECT_EQ(l.steps[0].check.clauses()[0].quantity, "selected");
}

TEST(LessonTest, MalformedFilesNameTheLineColumnAndField) {
  // An unknown quantity, on line 7 where the check is.
  std::string text = kMinimal;
  text.replace(text.find("selected >= 1"), 13, "selcted >= 1");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("bad.toml:7:"), std::string::npos) << e;
  EXPECT_NE(e.find("steps[0].check"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown quantity 'selcted'"), std::string::npos) << e;
  // An unknown key in a step, a bad action, a text of one sentence, TOML syntax.
  EXPECT_NE(error_of(std::string(kMinimal) + "colour = 1\n").find("bad.toml:8:1"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "actions = [\"jump\"]\n").find("unknown action"),
            std::string::npos);
  text = kMinimal;
  text.replace(text.find("One sentence. Two sentences."), 28, "Only one.");
  EXPECT_NE(error_of(text).find("has 1 sentence"), std::string::npos) << error_of(text);
  EXPECT_NE(error_of("[lesson\n").find("bad.toml:1:"), std::string::npos);
  EXPECT_NE(error_of("[scene]\nseed = 1\n").find("needs a [lesson] table"), std::string::npos);
  // A scene table of the lesson is checked as in a scene file.
  EXPECT_NE(error_of(std::string(kMinimal) + "[robot]\nposture = \"flying\"\n").find("robot.posture"),
            std::string::npos);
  // Names compared with numbers, numbers with names.
  text = kMinimal;
  text.replace(text.find("selected >= 1"), 13, "mode >= 1");
  EXPECT_NE(error_of(text).find("compare it with =="), std::string::npos);
  text = kMinimal;
  text.replace(text.find("selected >= 1"), 13, "sigma == four");
  EXPECT_NE(error_of(text).find("not a number"), std::string::npos);
}

// The contacts rule and the fields as actions, checked when the file loads: a bad value is
// an error at the action's own place in the list (line 9, column 3 of its element).
TEST(LessonTest, ContactsAndFieldsActionsTakeTheirValuesAndRefuseOthers) {
  const Lesson l = parse_lesson(std::string(kMinimal) +
                                    "actions = [\"contacts part\", \"fields every_taxel\", "
                                    "\"contacts represented\", \"fields virtual\"]\n",
                                "min.toml", robot());
  ASSERT_EQ(l.steps[0].actions.size(), 4u);
  EXPECT_EQ(l.steps[0].actions[0].verb, "contacts");
  EXPECT_EQ(l.steps[0].actions[0].args, std::vector<std::string>{"part"});
  EXPECT_EQ(l.steps[0].actions[1].verb, "fields");
  EXPECT_EQ(l.steps[0].actions[1].args, std::vector<std::string>{"every_taxel"});
  const auto bad = [](const std::string& second) {
    return error_of(std::string(kMinimal) + "actions = [\n  \"pause\",\n  \"" + second + "\",\n]\n");
  };
  std::string e = bad("contacts everything");
  EXPECT_NE(e.find("bad.toml:10:3: steps[0].actions[1]: action 'contacts everything': expected "
                   "represented or part, got 'everything'"),
            std::string::npos)
      << e;
  e = bad("fields all");
  EXPECT_NE(e.find("bad.toml:10:3: steps[0].actions[1]: action 'fields all': expected virtual "
                   "or every_taxel, got 'all'"),
            std::string::npos)
      << e;
  EXPECT_NE(bad("contacts").find("takes 1 argument"), std::string::npos);
  EXPECT_NE(bad("fields virtual every_taxel").find("takes 1 argument"), std::string::npos);
  // An unknown action is located at its element too, and the known ones listed.
  e = bad("contact part");
  EXPECT_NE(e.find("bad.toml:10:3: steps[0].actions[1]: action 'contact part': unknown action"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("contacts, fields"), std::string::npos) << e;
  // The checks read them as names.
  std::string text = kMinimal;
  text.replace(text.find("selected >= 1"), 13, "contact_rule == part and fields == every_taxel");
  const Lesson checked = parse_lesson(text, "min.toml", robot());
  LessonContext now;
  EXPECT_FALSE(checked.steps[0].check.holds(now, now));  // the defaults: represented, virtual
  now.contact_rule = "part";
  now.fields = "every_taxel";
  EXPECT_TRUE(checked.steps[0].check.holds(now, now));
  text = kMinimal;
  text.replace(text.find("selected >= 1"), 13, "fields == all");
  EXPECT_NE(error_of(text).find("every_taxel"), std::string::npos) << error_of(text);
}

TEST(LessonTest, TheNumberOfStepsAndClausesIsCapped) {
  std::string text = "[lesson]\ntitle = \"T\"\n";
  for (std::size_t i = 0; i <= Lesson::kMaxSteps; ++i)
    text += "[[steps]]\ntitle = \"S\"\ntext = \"A. B.\"\ntask = \"t\"\ncheck = \"paused == 1\"\n";
  EXPECT_NE(error_of(text).find("at most " + std::to_string(Lesson::kMaxSteps) + " steps"), std::string::npos) << error_of(text);
  std::string clauses = "paused == 1";
  for (std::size_t i = 0; i < LessonCheck::kMaxClauses; ++i) clauses += " and paused == 1";
  std::string many = kMinimal;
  many.replace(many.find("selected >= 1"), 13, clauses);
  EXPECT_NE(error_of(many).find("at most 8 clauses"), std::string::npos);
}

TEST(LessonTest, SentencesAreCountedAsAReaderWould) {
  EXPECT_EQ(count_sentences("One. Two? Three!"), 3);
  EXPECT_EQ(count_sentences("The paper's Fig. 6 shows it. A threshold of 0.4 means 40%."), 2);
  EXPECT_EQ(count_sentences("Taxels (e.g. on the forearm) learn. Then they predict"), 2);
  EXPECT_EQ(count_sentences(""), 0);
}

TEST(LessonTest, CountsAreSeenFromTheStepsStart) {
  const LessonCheck c = LessonCheck::parse({"contacts(l_forearm) >= 2 and sigma == 4"}, {});
  LessonContext start, now;
  start.contacts[SkinPartId::LeftForearm] = 5;
  now.contacts[SkinPartId::LeftForearm] = 6;
  now.sigma = 3.9999999;  // a float slider's value
  EXPECT_FALSE(c.holds(now, start));
  now.contacts[SkinPartId::LeftForearm] = 7;
  EXPECT_TRUE(c.holds(now, start));
  const auto r = c.evaluate(now, start);
  EXPECT_EQ(r[0].now, "2");
  // No peak yet (NaN) satisfies no comparison.
  const LessonCheck p = LessonCheck::parse({"peak <= 100"}, {});
  EXPECT_FALSE(p.holds(now, start));
  now.inspected_peak = -0.05;
  EXPECT_TRUE(p.holds(now, start));
  EXPECT_EQ(p.evaluate(now, start)[0].now, "-5 cm");
}

TEST(LessonTest, EveryShippedLessonLoads) {
  const auto files = lesson_files(resource_file("scenes", "lessons"));
  ASSERT_EQ(files.size(), 7u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const Lesson l = load_lesson(f, robot());
    EXPECT_GE(l.steps.size(), 3u);
    for (const LessonStep& s : l.steps) EXPECT_FALSE(s.check.empty());
  }
  EXPECT_TRUE(find_lesson(resource_file("scenes", "lessons"), "03").has_value());
  EXPECT_TRUE(find_lesson(resource_file("scenes", "lessons"), "magnet-reaching").has_value());
  EXPECT_FALSE(find_lesson(resource_file("scenes", "lessons"), "juggling").has_value());
}

}  // namespace
}  // namespace periskin
