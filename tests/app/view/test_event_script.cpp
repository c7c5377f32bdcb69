// The viewer's event script: every form it reads, the order and timing of the events it
// hands out, and a clear "file:line:" error for each kind of bad line.
#include <gtest/gtest.h>

#include <set>

#include "event_script.hpp"
#include "view_keys.hpp"

namespace activemap::app::view {
namespace {

TEST(EventScript, ReadsClicksKeysAndQuitByFrameOrTime) {
  const auto s = parse_event_script(
      "# a demo\n"
      "frame 3 click 320.5 250   # on the desk\n"
      "\n"
      "frame 5 right-click 10 20\n"
      "at 1.5 key space\n"
      "frame 9 key f12\n"
      "frame 12 quit\n",
      "demo.txt");
  ASSERT_TRUE(s.ok()) << s.why();
  ASSERT_EQ(s->size(), 5u);
  const ScriptEvent& c = (*s)[0];
  EXPECT_EQ(c.kind, ScriptEvent::Kind::click);
  EXPECT_EQ(c.at_frame, 3);
  EXPECT_FALSE(c.at_s);
  EXPECT_DOUBLE_EQ(c.u, 320.5);
  EXPECT_DOUBLE_EQ(c.v, 250.0);
  EXPECT_EQ(c.line, 2);
  EXPECT_EQ((*s)[1].kind, ScriptEvent::Kind::right_click);
  EXPECT_EQ((*s)[1].line, 4);
  EXPECT_EQ((*s)[2].kind, ScriptEvent::Kind::key);
  EXPECT_EQ((*s)[2].key, "space");
  EXPECT_DOUBLE_EQ(*(*s)[2].at_s, 1.5);
  EXPECT_EQ((*s)[3].key, "f12");
  EXPECT_EQ((*s)[4].kind, ScriptEvent::Kind::quit);
}

TEST(EventScript, QueueHandsOutEventsWhenDueInScriptOrder) {
  auto s = parse_event_script("frame 2 key p\nat 0.5 key n\nframe 2 key o\nframe 4 quit\n", "x");
  ASSERT_TRUE(s.ok()) << s.why();
  EventQueue q(*s);
  EXPECT_TRUE(q.due(0, 0.0).empty());
  EXPECT_TRUE(q.due(1, 0.9).empty());
  auto at2 = q.due(2, 0.1);  // frame 2 is due, the "at 0.5" line is not: it holds the rest
  ASSERT_EQ(at2.size(), 1u);
  EXPECT_EQ(at2[0].key, "p");
  auto later = q.due(3, 0.6);  // now the timed one and the frame-2 one after it
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[0].key, "n");
  EXPECT_EQ(later[1].key, "o");
  EXPECT_FALSE(q.empty());
  auto last = q.due(10, 9.0);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].kind, ScriptEvent::Kind::quit);
  EXPECT_TRUE(q.empty());
}

TEST(EventScript, BadLinesNameTheFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frame x click 1 2", "s.txt:1: \"frame\" needs a frame number"},
      {"\nframe -1 key p", "s.txt:2: \"frame\" needs a frame number"},
      {"frame 1.5 key p", "frame number"},
      {"at -2 key p", "\"at\" needs seconds"},
      {"soon key p", "starts with \"frame N\" or \"at SECONDS\""},
      {"frame 1", "no action"},
      {"frame 1 click 3", "needs the image pixel"},
      {"frame 1 click 3 nan", "needs the image pixel"},
      {"frame 1 key ctrl", "unknown key \"ctrl\""},
      {"frame 1 dance", "unknown action \"dance\""},
      {"frame 1 quit now", "unexpected \"now\""},
  };
  for (const auto& [text, expected] : cases) {
    const auto s = parse_event_script(text, "s.txt");
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.why().find(expected), std::string::npos) << text << " -> " << s.why();
  }
  EXPECT_FALSE(read_event_script("/nonexistent/events.txt").ok());
}

TEST(ViewKeys, EveryBindingHasItsActionAndNamesAreUnique) {
  std::set<std::string> seen;
  for (const KeyBinding& b : key_bindings())
    for (const std::string& k : b.keys) {
      EXPECT_TRUE(seen.insert(k).second) << k << " bound twice";
      EXPECT_EQ(action_for_key(k), b.action) << k;
    }
  EXPECT_EQ(action_for_key("space"), ViewAction::toggle_pause);
  EXPECT_EQ(action_for_key("escape"), ViewAction::quit);
  EXPECT_EQ(action_for_key("s"), ViewAction::screenshot);
  EXPECT_FALSE(action_for_key("x"));
  EXPECT_NE(key_names().find("f12"), std::string::npos);
}

}  // namespace
}  // namespace activemap::app::view
