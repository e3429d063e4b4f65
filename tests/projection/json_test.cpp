// Json (projection/json.h): what dump() writes, parse_json() reads back to the same text;
// anything that is not JSON is an input error naming the file and the byte.
#include "projection/json.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "core/error.h"

namespace vst::projection {
namespace {

TEST(Json, ParseReadsBackWhatDumpWrote) {
  Json inner = Json::object().set("camera", "a \"b\"\n\\c\x01").set("frame", std::uint64_t(3)).set("x", 0.1);
  const Json j = Json::object()
                     .set("format", "vst-metrics")
                     .set("format_version", 1)
                     .set("big", std::int64_t(1) << 53)
                     .set("tiny", -1.25e-300)
                     .set("nan", std::numeric_limits<double>::quiet_NaN())
                     .set("flags", Json(Json::Array{true, false, nullptr}))
                     .set("empty", Json::array())
                     .set("none", Json::object())
                     .set("records", Json(Json::Array{inner, inner}));
  const std::string text = j.dump();
  const Json back = parse_json(text, "m.json");
  EXPECT_EQ(back.dump(), text);
  EXPECT_EQ(*back.find("format")->text(), "vst-metrics");
  EXPECT_EQ(back.find("format_version")->integer(), 1);
  EXPECT_EQ(back.find("big")->integer(), std::int64_t(1) << 53);
  EXPECT_EQ(back.find("tiny")->number(), -1.25e-300);
  EXPECT_FALSE(back.find("tiny")->integer());
  const Json& rec = (*back.find("records")->items())[1];
  EXPECT_EQ(*rec.find("camera")->text(), "a \"b\"\n\\c\x01");
  EXPECT_EQ(rec.find("frame")->integer(), 3);
  EXPECT_EQ(back.find("missing"), nullptr);
  EXPECT_EQ(back.find("format")->items(), nullptr);
}

TEST(Json, NotJsonIsAnInputErrorAtItsByte) {
  for (const std::string& bad :
       std::vector<std::string>{"", "{", "{\"a\": }", "{\"a\": 1,}", "[1 2]", "{\"a\": 1} x", "\"open", "01x", "-",
                                "{\"a\": tru}", "[\"\\q\"]", std::string(100, '[')}) {
    try {
      parse_json(bad, "m.json");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::InputFile);
      EXPECT_EQ(e.where().file, "m.json");
      EXPECT_GE(e.where().byte_offset, 0);
      EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace vst::projection
