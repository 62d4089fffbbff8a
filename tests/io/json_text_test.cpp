// json_text: text from outside that is not valid UTF-8 is replaced, never a failed document.
#include "microrov/io/json_text.hpp"

#include <gtest/gtest.h>

namespace microrov::io {
namespace {

TEST(JsonText, InvalidUtf8FromOutsideIsReplacedNotThrown) {
  // A 50-byte STATUSTEXT chunk that cuts a three-byte character after its first two bytes.
  const nlohmann::json j = {{"event", "vehicle: 20 \xE2\x82"}, {"t", 1.5}};
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);  // what a plain dump does
  const std::string text = json_text(j, -1);
  EXPECT_EQ(text, "{\"event\":\"vehicle: 20 \xEF\xBF\xBD\",\"t\":1.5}");
  EXPECT_EQ(nlohmann::json::parse(text)["t"], 1.5);
  EXPECT_EQ(json_text({{"a", "\xFF"}}), "{\n  \"a\": \"\xEF\xBF\xBD\"\n}");
}

}  // namespace
}  // namespace microrov::io
