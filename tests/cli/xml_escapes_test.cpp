// XML we write (JUnit reports, SVG, the HTML report) keeps the characters a terminal would act on
// out of the file as character references, as JSON does with \uXXXX (the hostile suite's check
// of JUnit output found a model's U+202E raw in the failure text).
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"
#include "common/xml_escape.h"

namespace {

using namespace rc::testing;

TEST(XmlEscapes, UnsafeCharactersBecomeCharacterReferences) {
  EXPECT_EQ(rc::xmlEscape("a\xe2\x80\xae" "b\xc2\x85" "c\x7f" "d\xe2\x81\xa6"), "a&#x202E;b&#x0085;c&#x007F;d&#x2066;");
  EXPECT_EQ(rc::xmlEscape("\xd8\x9c\xe2\x80\x8e\xe2\x80\x8f"), "&#x061C;&#x200E;&#x200F;");
  // Printable text, entities and the C0 rule are as before; bytes that are not UTF-8 pass through.
  EXPECT_EQ(rc::xmlEscape("\xc3\xa9 \xe2\x80\xa6 <&>\"' \x01\t\n\xff"), "\xc3\xa9 \xe2\x80\xa6 &lt;&amp;&gt;&quot;&apos;  \t\n\xff");
}

TEST(XmlEscapes, JUnitFailureTextIsEscaped) {
  TempProject p(Files{{"m.rct", "stm S {\n  var s : string = \"x\xe2\x80\xaey\xc2\x85z\"\n  initial i\n  state A { }\n"
                                "  transition t { from i to A }\n}\n"},
                      {"m.assertions", "assertion a : S is deadlock-free\n"}});
  auto r = runStdout("verify --format junit " + p.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.find("\xe2\x80\xae"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\xc2\x85"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("s = &quot;x&#x202E;y&#x0085;z&quot;"), std::string::npos) << r.output;
}

}  // namespace
