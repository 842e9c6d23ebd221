// The input script format: every verb, and errors by file:line:column.
#include "app/gui/input_events.h"

#include <gtest/gtest.h>

namespace mm::app {
namespace {

TEST(InputScript, ParsesEveryVerbSortedByFrame) {
  const char* text =
      "# a comment\n"
      "3 scroll 2\n"
      "0 move 10 20   # trailing comment\n"
      "1 drag left 100 50 130 40\n"
      "5 key follow\n"
      "6 drop clip.bvh /abs/a.asf\n"
      "7 press right\n"
      "8 release right\n"
      "9 scroll -1 0.5\n";
  auto r = parseInputScript(text, "s.txt", "/base");
  ASSERT_TRUE(r) << r.error().what();
  const auto& e = *r;
  ASSERT_EQ(e.size(), 11u);
  for (size_t i = 1; i < e.size(); ++i) EXPECT_LE(e[i - 1].frame, e[i].frame);
  EXPECT_EQ(e[0].frame, 0);
  EXPECT_EQ(e[0].event.kind, InputEvent::Kind::kCursor);
  EXPECT_DOUBLE_EQ(e[0].event.y, 20.0);
  // drag: move + press at 1, move at 2, release at 3 (before the scroll of frame 3: stable)
  EXPECT_EQ(e[1].frame, 1);
  EXPECT_EQ(e[2].event.kind, InputEvent::Kind::kButton);
  EXPECT_TRUE(e[2].event.pressed);
  EXPECT_EQ(e[3].frame, 2);
  EXPECT_DOUBLE_EQ(e[3].event.x, 130.0);
  EXPECT_EQ(e[4].frame, 3);
  EXPECT_EQ(e[4].event.kind, InputEvent::Kind::kScroll);  // the scroll line came first in the file
  EXPECT_EQ(e[5].event.kind, InputEvent::Kind::kButton);
  EXPECT_FALSE(e[5].event.pressed);
  EXPECT_EQ(e[6].event.kind, InputEvent::Kind::kKey);
  EXPECT_EQ(e[6].event.key, InputKey::kFollow);
  ASSERT_EQ(e[7].event.paths.size(), 2u);
  EXPECT_EQ(e[7].event.paths[0], std::filesystem::path("/base/clip.bvh"));
  EXPECT_EQ(e[7].event.paths[1], std::filesystem::path("/abs/a.asf"));
  EXPECT_EQ(e[8].event.button, 1);
  EXPECT_DOUBLE_EQ(e[10].event.x, 0.5);
  EXPECT_DOUBLE_EQ(e[10].event.y, -1.0);
}

TEST(InputScript, ErrorsNameLineAndColumn) {
  struct Case {
    const char* text;
    int line, column;
    const char* expected;
  };
  const Case cases[] = {
      {"x move 1 2\n", 1, 1, "a frame number"},
      {"0 move 1 2\n1 jump\n", 2, 3, "an event"},
      {"0 move 1\n", 1, 9, "X Y"},
      {"0 press up\n", 1, 9, "left, right or middle"},
      {"0 key q\n", 1, 7, "one key"},
      {"0 drop\n", 1, 7, "file paths"},
      {"0 move 1 2 3\n", 1, 12, "the end of the line"},
      {"-1 scroll 1\n", 1, 1, "a frame number"},
      // Found by input_script_fuzz: a frame "nan" reached a cast to int (undefined behaviour).
      {"nan move 1 2\n", 1, 1, "a frame number"},
      {"0 move inf 2\n", 1, 8, "X Y"},
      {"0 scroll nan\n", 1, 10, "a wheel"},
  };
  for (const Case& c : cases) {
    auto r = parseInputScript(c.text, "s.txt");
    ASSERT_FALSE(r) << c.text;
    EXPECT_EQ(r.error().line, c.line) << c.text << r.error().what();
    EXPECT_EQ(r.error().column, c.column) << c.text << r.error().what();
    EXPECT_NE(r.error().what().find(c.expected), std::string::npos) << r.error().what();
    EXPECT_NE(r.error().what().find("s.txt"), std::string::npos) << r.error().what();
  }
}

}  // namespace
}  // namespace mm::app
