// The strict TOML reader behind scene files: types, ranges, unknown keys, nested
// tables and arrays of tables, and the file:line:col of every value it reads.
#include "sim/toml_reader.h"

#include <gtest/gtest.h>

#include <functional>

#include "core/error.h"
#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin {
namespace {

using testing::error_of;

TEST(TomlReader, ReadsEveryTypeItOffers) {
  TomlDocument doc(
      "name = \"a\"\nflag = true\nx = 2\ny = 0.5\nv = [1, 2.5, 3]\nwords = [\"p\", \"q\"]\n"
      "[t]\nk = 1\n[[list]]\na = 1\n[[list]]\na = 2\n",
      "r.toml");
  TomlTable root = doc.root();
  EXPECT_EQ(root.get_string("name"), "a");
  EXPECT_EQ(root.get_bool("flag"), true);
  EXPECT_EQ(root.get_number("x", 0, 10), 2.0);  // an integer where a number is expected
  EXPECT_EQ(root.get_number("y", 0, 1), 0.5);
  EXPECT_EQ(root.get_int("x", 0, 10), 2);
  EXPECT_EQ(root.get_vec3("v"), Vec3(1, 2.5, 3));
  EXPECT_EQ(root.get_strings("words"), (std::vector<std::string>{"p", "q"}));
  auto t = root.get_table("t");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->path(), "t");
  EXPECT_EQ(t->get_int("k", 0, 5), 1);
  t->finish();
  auto list = root.get_tables("list");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].path(), "list[1]");
  EXPECT_EQ(list[1].get_int("a", 0, 5), 2);
  EXPECT_EQ(list[0].get_int("a", 0, 5), 1);
  EXPECT_NO_THROW(root.finish());
  EXPECT_FALSE(root.get_string("absent"));
  EXPECT_TRUE(root.get_tables("absent").empty());
}

TEST(TomlReader, KeysComeInFileOrder) {
  TomlDocument doc("b = 1\na = 2\nc = 3\n", "o.toml");
  EXPECT_EQ(doc.root().keys(), (std::vector<std::string>{"b", "a", "c"}));
}

TEST(TomlReader, WrongTypesAndRangesNameTheValue) {
  TomlDocument doc("s = 3\nn = \"x\"\nr = 20\ni = 1.5\nv = [1, 2]\nw = [1, \"a\"]\n", "e.toml");
  TomlTable root = doc.root();
  Error e = error_of([&] { root.get_string("s"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().field, "s");
  EXPECT_NE(e.message().find("expected a string, found an integer"), std::string::npos);
  e = error_of([&] { root.get_number("n", 0, 1); });
  EXPECT_EQ(e.where().line, 2);
  e = error_of([&] { root.get_number("r", 0, 10); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(e.message().find("out of range [0, 10]"), std::string::npos) << e.what();
  e = error_of([&] { root.get_int("i", 0, 10); });
  EXPECT_NE(e.message().find("expected an integer"), std::string::npos);
  e = error_of([&] { root.get_vec3("v"); });
  EXPECT_NE(e.message().find("expected 3 numbers"), std::string::npos);
  e = error_of([&] { root.get_numbers("w", 0, 10); });
  EXPECT_EQ(e.where().line, 6);
  EXPECT_EQ(e.where().column, 9);  // the element itself
  EXPECT_NE(e.message().find("element 1"), std::string::npos);
}

TEST(TomlReader, NonFiniteNumbersAreRefused) {
  TomlDocument doc("a = nan\nb = inf\n", "f.toml");
  TomlTable root = doc.root();
  EXPECT_THROW(root.get_number("a", -1e308, 1e308), Error);
  EXPECT_THROW(root.get_number("b", -1e308, 1e308), Error);
}

TEST(TomlReader, AnUnreadKeyIsATypo) {
  TomlDocument doc("known = 1\n[t]\nsize = 2\nszie = 3\n", "u.toml");
  TomlTable root = doc.root();
  root.get_int("known", 0, 5);
  auto t = root.get_table("t");
  t->get_int("size", 0, 5);
  const Error e = error_of([&] { t->finish(); });
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().field, "t.szie");
  EXPECT_NE(e.message().find("unknown key 'szie'"), std::string::npos);
}

TEST(TomlReader, SyntaxErrorsAreLocated) {
  const Error e = error_of([] { TomlDocument("a = 1\nb = = 2\n", "s.toml"); });
  EXPECT_EQ(e.where().file, "s.toml");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_GT(e.where().column, 0);
}

TEST(TomlReader, RecordsWhereEveryValueItReadStands) {
  TomlDocument doc("[skin]\nselected = [\"a\", \"b\"]\n[[showers]]\nslot = 3\n", "l.toml");
  TomlTable root = doc.root();
  root.get_table("skin")->get_strings("selected");
  root.get_tables("showers")[0].get_int("slot", 0, 10);
  const FieldLocations& at = doc.locations();
  ASSERT_TRUE(at.count("skin.selected[1]"));
  EXPECT_EQ(at.at("skin.selected[1]").line, 2);
  EXPECT_EQ(at.at("skin.selected[1]").column, 18);
  EXPECT_EQ(at.at("skin.selected[1]").field, "skin.selected[1]");
  ASSERT_TRUE(at.count("showers[0].slot"));
  EXPECT_EQ(at.at("showers[0].slot").line, 4);
  EXPECT_EQ(at.at("showers[0].slot").file, "l.toml");
  EXPECT_FALSE(at.count("showers[0].part"));  // not read: not recorded
}

TEST(TomlReader, LoadReadsAFileAndRefusesADirectory) {
  testing::TempDir dir;
  write_file_atomic(dir / "a.toml", "x = 1\n");
  TomlDocument doc = TomlDocument::load(dir / "a.toml");
  EXPECT_EQ(doc.root().get_int("x", 0, 2), 1);
  const Error e = error_of([&] { TomlDocument::load(dir.path()); });
  EXPECT_NE(e.message().find("directory"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace periskin
