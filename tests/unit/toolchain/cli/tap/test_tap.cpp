// syncarm-tap's pure parts: which samples pass, what their JSON lines say (read back
// with nlohmann::json, an independent parser), and the events derived from frames.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "toolchain/cli/tap/tap_events.hpp"
#include "toolchain/cli/tap/tap_frames.hpp"

namespace {

using namespace syncarm;
using tap::Reject;

syncarm_msg_Telemetry frame(std::uint32_t seq, std::uint8_t mode = 1) {
  syncarm_msg_Telemetry t{};
  t.run_id = 7;
  t.seq = seq;
  t.episode = 1;
  t.episode_tick = 100 * seq;
  t.mode = mode;
  t.r_ax = 0.1 + 1e-17 * seq;  // not a short decimal: the line must keep every bit
  t.r_tx = 1.0 / 3.0;
  t.theta = 0.05;
  t.first_entry = -1.0;
  t.exec_mean_us[1] = 21;
  t.exec_max_us[1] = 54;
  return t;
}

std::vector<std::string> texts(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& l : lines) {
    const auto j = nlohmann::json::parse(l);
    EXPECT_EQ(j.at("type"), "event");
    out.push_back(j.at("text"));
  }
  return out;
}

TEST(TapChecks, OtherRunAndBadValuesAreRefused) {
  syncarm_msg_Telemetry t = frame(1);
  EXPECT_EQ(tap::check(t, 7), Reject::kNone);
  EXPECT_EQ(tap::check(t, 8), Reject::kOtherRun);
  t.mode = 3;
  EXPECT_EQ(tap::check(t, 7), Reject::kBadValue);
  t = frame(1);
  t.hold_reason = 9;  // rta, the last reason
  EXPECT_EQ(tap::check(t, 7), Reject::kNone);
  t.hold_reason = 10;
  EXPECT_EQ(tap::check(t, 7), Reject::kBadValue);
  t = frame(1);
  t.rta_mode = 3;
  EXPECT_EQ(tap::check(t, 7), Reject::kBadValue);
  t = frame(1);
  t.rta_rate_margin_rad_s = -std::numeric_limits<double>::infinity();  // a non-finite command's
  EXPECT_EQ(tap::check(t, 7), Reject::kNone);
  t = frame(1);
  t.theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(tap::check(t, 7), Reject::kBadValue);

  syncarm_msg_NavState n{};
  n.run_id = 7;
  n.q0[0] = 1.0;
  n.target_q[0] = 1.0;
  EXPECT_EQ(tap::check(n, 7), Reject::kNone);
  n.q0[0] = 1.03;  // |q| off by 3 %: the FSW refuses it too
  EXPECT_EQ(tap::check(n, 7), Reject::kBadValue);
  n.q0[0] = 1.0;
  n.r0[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(tap::check(n, 7), Reject::kBadValue);

  syncarm_msg_EpisodeStatus s{};
  s.run_id = 7;
  s.state = 4;
  EXPECT_EQ(tap::check(s, 7), Reject::kBadValue);
  syncarm_msg_JointState js{};
  js.run_id = 6;
  EXPECT_EQ(tap::check(js, 7), Reject::kOtherRun);
}

TEST(TapLines, TelemetryReadsBackBitExact) {
  syncarm_msg_Telemetry t = frame(3);
  t.mode = 2;
  t.hold_reason = 2;
  t.exec_tick = 0x1234567890ULL;
  const auto j = nlohmann::json::parse(tap::telemetryLine(t));
  EXPECT_EQ(j.at("type"), "telemetry");
  EXPECT_EQ(j.at("seq"), 3u);
  EXPECT_EQ(j.at("exec_tick").get<std::uint64_t>(), 0x1234567890ULL);
  EXPECT_EQ(j.at("mode_name"), "HOLD");
  EXPECT_EQ(j.at("hold_reason_name"), "nav-stale");
  EXPECT_EQ(j.at("r_ax").get<double>(), t.r_ax);
  EXPECT_EQ(j.at("r_tx").get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j.at("theta_deg").get<double>(), t.theta * 180.0 / M_PI);  // as telemetry.csv
  EXPECT_EQ(j.at("t_s").get<double>(), 3.0);
  EXPECT_EQ(j.at("groups"), nlohmann::json({"control", "guidance", "health", "telemetry"}));
  EXPECT_EQ(j.at("exec_max_us"), nlohmann::json({0, 54, 0, 0}));
}

TEST(TapLines, TelemetryCarriesTheRtaFields) {
  syncarm_msg_Telemetry t = frame(4);
  t.rta_enabled = 1;
  t.rta_mode = 1;
  t.rta_fired = 0x9;
  t.rta_to_recovery = 2;
  t.rta_to_primary = 1;
  t.rta_pair = 17;
  t.rta_clearance_margin_m = -0.0125;
  t.rta_rate_margin_rad_s = -std::numeric_limits<double>::infinity();
  const auto j = nlohmann::json::parse(tap::telemetryLine(t));
  EXPECT_EQ(j.at("rta_enabled"), 1u);
  EXPECT_EQ(j.at("rta_mode_name"), "recovery");
  EXPECT_EQ(j.at("rta_fired"), 9u);
  EXPECT_EQ(j.at("rta_to_recovery"), 2u);
  EXPECT_EQ(j.at("rta_to_primary"), 1u);
  EXPECT_EQ(j.at("rta_to_hold"), 0u);
  EXPECT_EQ(j.at("rta_pair"), 17u);
  EXPECT_EQ(j.at("rta_clearance_margin_m").get<double>(), -0.0125);
  EXPECT_TRUE(j.at("rta_rate_margin_rad_s").is_null());  // -inf
}

TEST(TapEvents, RtaSwitchesAreEvents) {
  tap::EventDeriver d;
  (void)d.onTelemetry(frame(1));
  syncarm_msg_Telemetry t = frame(2);
  t.rta_to_recovery = 2;
  t.rta_to_primary = 1;
  EXPECT_EQ(texts(d.onTelemetry(t)),
            (std::vector<std::string>{"RTA switches to DLS +2 (total 2)",
                                      "RTA back to the policy (total 1)"}));
  syncarm_msg_Telemetry h = frame(3);
  h.rta_to_recovery = 2;
  h.rta_to_primary = 1;
  h.rta_to_hold = 1;
  EXPECT_EQ(texts(d.onTelemetry(h)), std::vector<std::string>{"RTA holds +1 (total 1)"});
}

TEST(TapLines, StateCarriesPoseAndJoints) {
  syncarm_msg_NavState n{};
  n.run_id = 7;
  n.episode = 2;
  n.tick = 40;
  n.r0[2] = -5.0;
  n.q0[0] = 1.0;
  n.ee_R[0] = n.ee_R[4] = n.ee_R[8] = 1.0;
  syncarm_msg_JointState js{};
  js.tick = 40;
  js.qm[6] = 0.25;
  const auto j = nlohmann::json::parse(tap::stateLine(n, js));
  EXPECT_EQ(j.at("type"), "state");
  EXPECT_EQ(j.at("t_s").get<double>(), 0.4);
  EXPECT_EQ(j.at("r0"), nlohmann::json({0.0, 0.0, -5.0}));
  EXPECT_EQ(j.at("goal_R").size(), 9u);
  EXPECT_EQ(j.at("qm").at(6).get<double>(), 0.25);
  EXPECT_EQ(j.at("joint_tick"), 40u);
}

TEST(TapEvents, ModeHoldOverrunsAndRestart) {
  tap::EventDeriver d;
  EXPECT_EQ(texts(d.onTelemetry(frame(1))),
            std::vector<std::string>{"first telemetry frame: seq 1, mode SYNC"});
  EXPECT_TRUE(d.onTelemetry(frame(2)).empty());  // nothing changed
  syncarm_msg_Telemetry h = frame(3, 2);
  h.hold_reason = 2;
  h.overruns[0] = 2;
  h.first_entry = 12.5;
  EXPECT_EQ(texts(d.onTelemetry(h)),
            (std::vector<std::string>{"mode SYNC -> HOLD (nav-stale)",
                                      "entered the success box at 12.5 s",
                                      "control overruns +2 (total 2)"}));
  EXPECT_EQ(texts(d.onTelemetry(frame(1))),
            std::vector<std::string>{"telemetry seq went back (FSW restarted?): seq 1, mode SYNC"});
}

TEST(TapEvents, EpisodeStatesAndTheSimsStaleAnswer) {
  tap::EventDeriver d;
  syncarm_msg_EpisodeStatus s{};
  s.seq = 1;
  s.episode = 1;
  s.state = 1;
  s.total_steps = 20;
  EXPECT_EQ(texts(d.onStatus(s)), std::vector<std::string>{"episode 1 running (20 agent steps)"});
  EXPECT_TRUE(d.onStatus(s).empty());  // progress, same state
  s.state = 2;
  s.final_r_ax = 0.01;
  s.final_r_tx = 0.02;
  EXPECT_EQ(texts(d.onStatus(s)),
            std::vector<std::string>{
                "episode 1 done: success no, final r~_ax 1.000 cm, r~_tx 2.000 cm"});
  s.seq = 2;  // the sim's answer to a resent SHUTDOWN: state 1 of the finished episode
  s.state = 1;
  EXPECT_TRUE(d.staleStatus(s));
  s.episode = 2;
  EXPECT_FALSE(d.staleStatus(s));
  s.episode = 1;  // a new sim of a new launcher: episode 1 and seq 1 again, news
  s.seq = 1;
  EXPECT_FALSE(d.staleStatus(s));
  EXPECT_EQ(texts(d.onStatus(s)), std::vector<std::string>{"episode 1 running (20 agent steps)"});
}

}  // namespace
