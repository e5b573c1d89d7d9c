// The run log reader (docs/EVENTLOG.md) and the run report.
#include "compiler/report/run_report.h"

#include <gtest/gtest.h>

#include <string>

#include "compiler/common/source.h"
#include "compiler/report/event_log.h"
#include "compiler/world/map_loader.h"

namespace vrpc::report {
namespace {

const std::string kSrc = VRPC_SOURCE_DIR;

// A small hand-written log following docs/EVENTLOG.md (hospital, two states).
const char* kHeader =
    R"({"type":"run_start","t":0.0,"format":"vrpc-run","version":1,"backend":"kinematic","task":"GF a","spec":"specs/x.mission","map":"maps/hospital.yaml","map_sha256":"","propositions":["a"],"nba_hoa":"HOA: v1\nStates: 2\nStart: 0\nAP: 1 \"a\"\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0] 1\n[!0] 0\nState: 1 {0}\n[0] 1\n[!0] 0\n--END--\n","cycles":1,"time_limit":60})"
    "\n";
const char* kBody =
    R"({"type":"gait","t":0.0,"gait":"trot","reason":"initial"}
{"type":"step","t":0.0,"from":0,"to":1,"edges":[[0,1]],"target":{"kind":"instance","at":[3,6],"id":"a_1","prop":"a"},"phase":"prefix","subgoal":0}
{"type":"pose","t":0.0,"at":[1,1.5],"yaw":0,"q":0,"gait":"trot"}
{"type":"label","t":0.0,"label":"{}","bits":0,"at":[1,1.5],"q":0}
{"type":"pose","t":0.5,"at":[2,2],"yaw":0,"q":0,"gait":"trot"}
{"type":"detections","t":0.6,"objects":[],"latency_us":900}
{"type":"declined","t":0.7,"from":0,"guard_of":{"edges":[[0,1]],"target":{"kind":"instance","at":[3,6],"id":"a_1"}},"label":"{}","reason":"a_1 <is> \"missing\" & gone"}
{"type":"rebind","t":0.7,"rule":"gate","reason":"not there","from":{"kind":"instance","at":[3,6],"id":"a_1"},"to":{"kind":"explore","at":[4,6],"region":"A","prop":"a"},"distance":2.5}
{"type":"gait","t":1.0,"gait":"walk","reason":"stairs 'S1' ahead"}
{"type":"pose","t":1.0,"at":[3,3],"yaw":0,"q":0,"gait":"walk"}
{"type":"world","t":1.2,"change":"new","id":"a#2","class":"a","at":[4,5],"source":"perception"}
{"type":"label","t":1.5,"label":"{a}","bits":1,"at":[4,4],"q":0}
{"type":"transition","t":1.5,"from":0,"to":1,"label":"{a}","at":[4,4],"planned":true,"accepting":true}
{"type":"contact","t":1.6,"at":[4.1,4],"action":"back off"}
{"type":"future_event","t":1.7,"x":1}
{"type":"pose","t":1.5,"at":[4,4],"yaw":0,"q":1,"gait":"walk"}
{"type":"outcome","t":2.0,"outcome":"completed","reason":"done","time":2.0,"path_length":4.2,"accepting_visits":1,"cycles":1,"transitions":1,"rebinds":1,"final_state":1,"frames":12,"perception_ms":2.5}
)";

RunLogRead read(const std::string& text) {
  return parse_run_log(std::make_shared<SourceFile>("run.jsonl", text));
}

std::string first_error(const RunLogRead& r) {
  RenderOptions o;
  return render_to_string(r.diags, o);
}

TEST(EventLog, ReadsEveryDocumentedEvent) {
  RunLogRead r = read(std::string(kHeader) + kBody);
  ASSERT_TRUE(r.log) << first_error(r);
  const RunLog& l = *r.log;
  EXPECT_EQ(l.backend, "kinematic");
  EXPECT_EQ(l.map, "maps/hospital.yaml");
  EXPECT_EQ(l.propositions, std::vector<std::string>{"a"});
  EXPECT_EQ(l.poses.size(), 4u);
  EXPECT_EQ(l.gaits.size(), 2u);
  EXPECT_EQ(l.steps.size(), 1u);
  EXPECT_EQ(l.steps[0].target.id, "a_1");
  ASSERT_EQ(l.transitions.size(), 1u);
  EXPECT_TRUE(l.transitions[0].accepting);
  EXPECT_EQ(l.world.size(), 1u);
  EXPECT_EQ(l.labels, 2u);
  EXPECT_EQ(l.detection_frames, 1u);
  ASSERT_TRUE(l.outcome);
  EXPECT_EQ(l.outcome->outcome, "completed");
  EXPECT_DOUBLE_EQ(l.outcome->path_length, 4.2);
  EXPECT_DOUBLE_EQ(l.outcome->frames, 12);
  EXPECT_DOUBLE_EQ(l.outcome->perception_ms, 2.5);
  EXPECT_DOUBLE_EQ(l.end_time, 2.0);
  // Decisions: declined and rebind at the last pose (no `at` of their own),
  // contact and the unknown event with... only contact has an `at`.
  ASSERT_EQ(l.decisions.size(), 3u);
  EXPECT_EQ(l.decisions[0].kind, "declined");
  EXPECT_DOUBLE_EQ(l.decisions[0].at.x, 2);
  EXPECT_NE(l.decisions[0].text.find("a_1 <is> \"missing\" & gone"), std::string::npos);
  EXPECT_EQ(l.decisions[1].kind, "rebind gate");
  EXPECT_NE(l.decisions[1].text.find("a_1 -> explore A for a"), std::string::npos)
      << l.decisions[1].text;
  EXPECT_EQ(l.decisions[2].kind, "contact");
  EXPECT_DOUBLE_EQ(l.decisions[2].at.x, 4.1);
  // The unknown event is listed with its fields.
  bool unknown = false;
  for (const LogEvent& e : l.events)
    if (e.type == "future_event") unknown = e.text.find("\"x\":1") != std::string::npos;
  EXPECT_TRUE(unknown);
}

TEST(EventLog, LooksLikeARunLog) {
  EXPECT_TRUE(looks_like_run_log(std::string(kHeader) + kBody));
  EXPECT_FALSE(looks_like_run_log("{\n  \"format\": \"vrpc-bundle\"\n}\n"));
  EXPECT_FALSE(looks_like_run_log("# a mission\n"));
  EXPECT_FALSE(looks_like_run_log(""));
}

TEST(EventLog, ErrorsAreLocatedAtTheLine) {
  RunLogRead r = read(std::string(kHeader) + "not json\n" + kBody);
  EXPECT_FALSE(r.log);
  EXPECT_NE(first_error(r).find("run.jsonl:2:1: error: line 2 is not a JSON object"),
            std::string::npos)
      << first_error(r);

  r = read(std::string(kHeader) + R"({"type":"pose","t":1,"at":[1,1]})"
                                  "\n");
  EXPECT_FALSE(r.log);
  EXPECT_NE(first_error(r).find("run.jsonl:2:1: error: event on line 2: field 'q' is missing"),
            std::string::npos)
      << first_error(r);

  r = read(std::string(kHeader) + R"({"type":"pose","t":1,"at":"here","q":0})"
                                  "\n");
  EXPECT_NE(first_error(r).find("field 'at' must be [x, y]"), std::string::npos);

  r = read(R"({"type":"pose","t":0,"at":[0,0],"q":0})"
           "\n");
  EXPECT_NE(first_error(r).find("the first event must be 'run_start', not 'pose'"),
            std::string::npos);

  std::string v2 = kHeader;
  v2.replace(v2.find("\"version\":1"), 11, "\"version\":2");
  r = read(v2);
  EXPECT_NE(first_error(r).find("run log version 2 is not supported"), std::string::npos);

  EXPECT_NE(first_error(read("")).find("empty run log"), std::string::npos);
}

TEST(EventLog, ACutShortLogStillReads) {
  std::string body = kBody;
  body = body.substr(0, body.find("{\"type\":\"outcome\""));  // no outcome line
  RunLogRead r = read(std::string(kHeader) + body + R"({"type":"pose","t":1.9,"at":[4,)");
  ASSERT_TRUE(r.log) << first_error(r);
  EXPECT_FALSE(r.log->outcome);
  ASSERT_EQ(r.diags.list().size(), 1u);
  EXPECT_EQ(r.diags.list()[0].name, "truncated-log");
}

TEST(RunReport, HandWrittenLogHasEveryElement) {
  RunLogRead r = read(std::string(kHeader) + kBody);
  ASSERT_TRUE(r.log);
  world::MapParse mp = world::load_map_file(kSrc + "/maps/hospital.yaml");
  ASSERT_TRUE(mp.map);
  std::string html = render(run_report(*r.log, *mp.map, nullptr));
  for (const char* id : {"outcome", "run-map-section", "run-map", "trajectory", "decision-0",
                         "decision-2", "run-automaton-section", "run-automaton", "run_nba_q0",
                         "timeline-section", "timeline", "events", "event-table"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("class=\"trajectory gait-trot\""), std::string::npos);
  EXPECT_NE(html.find("class=\"trajectory gait-walk\""), std::string::npos);
  EXPECT_NE(html.find("class=\"perceived perceived-new\""), std::string::npos);
  EXPECT_NE(html.find("class=\"node state accepting visited\""), std::string::npos);
  // The reason, escaped, as hover text of the decision marker.
  EXPECT_NE(html.find("a_1 &lt;is&gt; &quot;missing&quot; &amp; gone"), std::string::npos);
  EXPECT_EQ(html.find("a_1 <is>"), std::string::npos);
  EXPECT_NE(html.find("outcome-ok"), std::string::npos);
  // Decision markers and their event rows share a hover key.
  EXPECT_NE(html.find("<tr class=\"event-declined\" data-subgoal=\"d0\">"), std::string::npos);
  EXPECT_NE(html.find("id=\"decision-0\" class=\"decision decision-declined\" data-subgoal=\"d0\""),
            std::string::npos);
  EXPECT_NE(html.find("12, perception 2.5 ms a frame on average"), std::string::npos);
}

TEST(RunReport, RealLogWithItsBundle) {
  auto src = SourceFile::read(kSrc + "/tests/report/data/hospital.run.jsonl");
  RunLogRead r = parse_run_log(src);
  ASSERT_TRUE(r.log) << first_error(r);
  auto bsrc = SourceFile::read(kSrc + "/tests/report/data/hospital.bundle.json");
  bundle::BundleRead br = bundle::parse_bundle(bsrc);
  ASSERT_TRUE(br.bundle);
  world::MapParse mp = world::load_map_file(kSrc + "/maps/hospital.yaml");
  ASSERT_TRUE(mp.map);
  std::string html = render(run_report(*r.log, *mp.map, &*br.bundle));
  EXPECT_NE(html.find("id=\"plan-lasso-prefix\""), std::string::npos);
  EXPECT_NE(html.find("id=\"plan-lasso-suffix\""), std::string::npos);
  EXPECT_NE(html.find("id=\"trajectory\""), std::string::npos);
  EXPECT_NE(html.find("class=\"decision decision-declined\""), std::string::npos);
  EXPECT_GT(r.log->poses.size(), 10u);
  ASSERT_TRUE(r.log->outcome);
}

TEST(RunReport, TimelineOfAnEmptyRun) {
  RunLog l;
  std::string s = timeline_svg(l, {});
  EXPECT_NE(s.find("id=\"timeline\""), std::string::npos);
  EXPECT_NE(s.find("class=\"lane-nba\""), std::string::npos);
  EXPECT_NE(s.find("class=\"lane-gait\""), std::string::npos);
  EXPECT_NE(s.find("class=\"lane-events\""), std::string::npos);
}

}  // namespace
}  // namespace vrpc::report
