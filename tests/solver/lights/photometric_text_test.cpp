// Line and number reading shared by the photometric readers.
#include "solver/lights/photometric_text.h"

#include <gtest/gtest.h>

#include "core/error.h"

using namespace vst::lights;

TEST(PhotometricText, SplitsCrLfLfAndCr) {
  std::vector<TextLine> l = split_lines("a\r\nb\nc\rd");
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].text, "a");
  EXPECT_EQ(l[1].text, "b");
  EXPECT_EQ(l[2].text, "c");
  EXPECT_EQ(l[3].text, "d");
  EXPECT_EQ(l[3].number, 4);
  EXPECT_EQ(split_lines("x\r\n\r\ny\r\n").size(), 3u);  // empty lines keep their numbers
}

TEST(PhotometricText, NumbersRememberTheirLines) {
  std::vector<TextLine> l = split_lines("header\n1 2\n\n3.5e1\n0,25\n");
  NumberStream in(l, 1, "f.txt", true);
  EXPECT_EQ(in.next("a"), 1.0);
  EXPECT_EQ(in.last_line(), 2);
  EXPECT_EQ(in.next_int("b"), 2);
  EXPECT_EQ(in.next("c"), 35.0);
  EXPECT_EQ(in.last_line(), 4);
  EXPECT_EQ(in.next("d"), 0.25);  // decimal comma
  EXPECT_TRUE(in.at_end());
  try {
    in.next("e");
    FAIL();
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile);
    EXPECT_EQ(e.where().file, "f.txt");
    EXPECT_EQ(e.where().line, 5);
    EXPECT_NE(std::string(e.message()).find("truncated"), std::string::npos);
  }
}

TEST(PhotometricText, RejectsNonNumbersAndNonIntegers) {
  std::vector<TextLine> l = split_lines("1.5 abc\n");
  NumberStream in(l, 0, "g.txt");
  EXPECT_THROW(in.next_int("count"), vst::Error);  // 1.5 is not an integer
  try {
    in.next("value");
    FAIL();
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.message()).find("abc"), std::string::npos);
  }
  // Without decimal_comma a comma is not part of a number.
  std::vector<TextLine> c = split_lines("0,5\n");
  NumberStream strict(c, 0, "h.txt");
  EXPECT_THROW(strict.next("value"), vst::Error);
}
