#include "oneshot_calib/io/yaml_subset_parser.h"

#include <gtest/gtest.h>

#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

std::string json(const std::string& yaml) { return yamlToJson(yaml, "t.yaml", 64); }

std::string errorOf(const std::string& yaml, int max_depth = 64) {
  try {
    yamlToJson(yaml, "t.yaml", max_depth);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlSubsetParser, BlockMappingsSequencesAndFlowCollections) {
  EXPECT_EQ(json("a: 1\nb: -2.5\nc: text with spaces\n"), "{\"a\":1,\"b\":-2.5,\"c\":\"text with spaces\"}");
  EXPECT_EQ(json("a:\n  b: 1\n  c:\n    - x\n    - 'y z'\nd: \"q\\\"\"\n"),
            "{\"a\":{\"b\":1,\"c\":[\"x\",\"y z\"]},\"d\":\"q\\\"\"}");
  // A sequence may stand at the indentation of its key; entries may be mappings.
  EXPECT_EQ(json("boards:\n- {rows: 7, cols: 11, square_m: 0.0995}\n- rows: 5\n  cols: 13\n"),
            "{\"boards\":[{\"rows\":7,\"cols\":11,\"square_m\":0.0995},{\"rows\":5,\"cols\":13}]}");
  EXPECT_EQ(json("a:\n  - - 1\n    - 2\n  - []\n"), "{\"a\":[[1,2],[]]}");
  // Flow collections over several lines, as cv::FileStorage writes matrices.
  EXPECT_EQ(json("m: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: d\n   data: [ 1., 2.5e+02,\n       -3. ]\n"),
            "{\"m\":{\"type_id\":\"opencv-matrix\",\"rows\":1,\"cols\":3,\"dt\":\"d\",\"data\":[1.0,250.0,-3.0]}}");
  EXPECT_EQ(json("a: {b: [1, 2,], 'c d': {}}\n"), "{\"a\":{\"b\":[1,2],\"c d\":{}}}");
}

TEST(YamlSubsetParser, TypesScalarsAsOpenCvDoes) {
  EXPECT_EQ(json("a: 007\nb: +5\nc: 3000000000\nd: 1e-3\ne: .5\n"),
            "{\"a\":7,\"b\":5,\"c\":3e+09,\"d\":0.001,\"e\":0.5}");
  EXPECT_EQ(json("a: .inf\nb: -.Inf\nc: .NaN\nd: 1e999\n"), "{\"a\":.inf,\"b\":-.inf,\"c\":.nan,\"d\":.inf}");
  EXPECT_EQ(json("a: 1.5abc\nb: 09-Jan-2012 13:57:47\nc: '12'\nd: plumb_bob\n"),
            "{\"a\":\"1.5abc\",\"b\":\"09-Jan-2012 13:57:47\",\"c\":\"12\",\"d\":\"plumb_bob\"}");
  EXPECT_EQ(json("a: 'it''s'\nb: \"tab\\tnew\\nline\"\n"), "{\"a\":\"it's\",\"b\":\"tab\\tnew\\nline\"}");
}

TEST(YamlSubsetParser, CommentsDirectivesAndDocumentMarkers) {
  EXPECT_EQ(json("%YAML:1.0\n---\na: 1 # one\n# a whole line\nb: '#not' # but this\n...\n"),
            "{\"a\":1,\"b\":\"#not\"}");
  EXPECT_EQ(json("\n\n  a: 1\n  b: 2\r\n"), "{\"a\":1,\"b\":2}");
  EXPECT_EQ(json("# nothing\n"), "{}");
}

TEST(YamlSubsetParser, RejectsWhatIsOutsideTheSubsetWithTheLine) {
  EXPECT_EQ(errorOf("a: 1\nb: &anchor 2\n"), "t.yaml:2: unsupported YAML (a plain value starting with '&')");
  EXPECT_EQ(errorOf("a: *alias\n"), "t.yaml:1: unsupported YAML (a plain value starting with '*')");
  EXPECT_EQ(errorOf("a: |\n  text\n"), "t.yaml:1: unsupported YAML (a plain value starting with '|')");
  EXPECT_EQ(errorOf("a: !!str 1\n"), "t.yaml:1: unsupported tag !!str");
  EXPECT_EQ(errorOf("a: 1\na: 2\n"), "t.yaml:2: duplicate key \"a\"");
  EXPECT_EQ(errorOf("a: {b: 1, b: 2}\n"), "t.yaml:1: duplicate key \"b\"");
  EXPECT_EQ(errorOf("- a\n"), "t.yaml:1: the document is not a mapping");
  EXPECT_EQ(errorOf("a:\n\tb: 1\n"), "t.yaml:2: tab in the indentation");
  EXPECT_EQ(errorOf("a: [1, 2\n"), "t.yaml:1: flow collection not closed");
  EXPECT_EQ(errorOf("a: [1 2] 3\n"), "t.yaml:1: text after a flow collection");
  EXPECT_EQ(errorOf("a:\nb: 1\n"), "t.yaml:1: no value");
  EXPECT_EQ(errorOf("a: 1\n---\nb: 2\n"), "t.yaml:2: a second document (---)");
  EXPECT_EQ(errorOf("a: 1\n%YAML 1.2\n"), "t.yaml:2: directive inside the document");
  EXPECT_EQ(errorOf("  a: 1\nb: 2\n"), "t.yaml:2: indented less than the first line");
  EXPECT_EQ(errorOf("a: 1\n    b: 2\n"), "t.yaml:2: unexpected indentation");
  EXPECT_EQ(errorOf("a: b: c\n"), "t.yaml:1: a second node on the line of a key");
  EXPECT_EQ(errorOf("a: \"open\n"), "t.yaml:1: quoted string not closed on its line");
  EXPECT_EQ(errorOf("a: \"\\x41\"\n"), "t.yaml:1: unsupported escape \\x");
  EXPECT_EQ(errorOf("a: 1\n...\nb: 2\n"), "t.yaml:3: text after the end of the document (...)");
}

TEST(YamlSubsetParser, CountsNestedCollections) {
  EXPECT_EQ(errorOf("a: [[[1]]]\n", 3), "");
  EXPECT_EQ(errorOf("a: [[[[1]]]]\n", 3), "t.yaml:1: nested deeper than 3 levels");
  EXPECT_EQ(errorOf("a:\n b:\n  c:\n   d: 1\n", 3), "");
  EXPECT_EQ(errorOf("a:\n b:\n  c:\n   d:\n    e: 1\n", 3), "t.yaml:5: nested deeper than 3 levels");
  EXPECT_EQ(errorOf("a:\n - - - 1\n", 3), "");
  EXPECT_EQ(errorOf("a:\n - - - - 1\n", 3), "t.yaml:2: nested deeper than 3 levels");
  EXPECT_EQ(errorOf("a: " + std::string(100000, '[') + "\n").find("nested deeper than 64 levels"), 10u);
}

TEST(YamlSubsetParser, InputsThatHangOpenCvsParserEndInAnError) {
  // Found by fuzz_camera_info_yaml: each keeps cv::FileStorage's YAML parser busy for ever.
  for (const std::string text : {" w:9\ncaM-\no", "----a\n%\n\r", "%YAML:1.0\n---igamol{: 3\n  %Y0-,\n ",
                                 "%YAML:1.0\n---igamol{: 3\n  $Y0-,\n "}) {
    EXPECT_NE(errorOf(text), "") << text;
  }
}

}  // namespace
}  // namespace oneshot_calib::core
