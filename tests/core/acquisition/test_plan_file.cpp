// SPDX-License-Identifier: GPL-3.0-or-later
// Custom plans from a plan file: what it lists becomes the plan the guide follows (checked
// end to end against the simulated operator following it), and bad files are named with
// the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tensorcal/procedure.h"

using namespace tensorcal;

namespace {

const char* kPlan =
    "# tensorcal plan: three tilts, four headings each\r\n"
    "hold_s 0.5\n"
    "move_s 0.5   # a fast table\n"
    "two_pass no\n"
    "\n"
    "step x 0 0\n"
    "step x 0 90\n"
    "step x 0 180\n"
    "step x 0 270\n"
    "step x 60 0\n"
    "step x 60 90\n"
    "step x 60 180\n"
    "step x 60 270\n"
    "step y 45 0\n"
    "step y 45 90\n"
    "step y 45 180\n"
    "step y 45 270\n";

std::string errorOf(const char* text) {
    ProcedurePlan plan;
    const Status st = parsePlan(text, "my.plan", &plan);
    EXPECT_EQ(st.code, StatusCode::BadInput) << text;
    return st.message;
}

}  // namespace

TEST(PlanFile, ListsTheStepsTheGuideFollows) {
    ProcedurePlan plan;
    ASSERT_TRUE(parsePlan(kPlan, "three.plan", &plan).ok());
    ASSERT_EQ(plan.steps.size(), 12u);
    EXPECT_DOUBLE_EQ(plan.hold_s, 0.5);
    EXPECT_DOUBLE_EQ(plan.move_s, 0.5);
    EXPECT_FALSE(plan.two_pass);
    EXPECT_EQ(plan.steps[9].tilt_axis, 1);
    EXPECT_DOUBLE_EQ(plan.steps[9].tilt_deg, 45.0);
    EXPECT_DOUBLE_EQ(plan.steps[9].heading_deg, 90.0);
    EXPECT_EQ(
        stepInstruction(plan, 4),
        "Step 5 of 12: tilt the vertical axis to 60\u00b0 about x, turn the table to 0\u00b0, "
        "hold 0.5 s.");
    EXPECT_EQ(stepInstruction(plan, 5), "Step 6 of 12: turn the table to 90\u00b0, hold 0.5 s.");
    // The simulated operator follows it at 20 Hz: every step recorded, in order, and the 12
    // orientations (three tilts, two axes) identify the 24 parameters.
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.3;
    ProcedureSimulator sim(so, plan);
    ProcedureTracker tracker;
    for (std::size_t i = 0; static_cast<double>(i) / 20.0 <= sim.duration_s(); ++i) {
        const Sample s = sim.sampleAt(static_cast<double>(i) / 20.0);
        tracker.add(std::span(&s, 1));
    }
    const GuideState g = guideState(plan, tracker);
    EXPECT_EQ(g.step, 12);
    EXPECT_TRUE(g.finished);
    EXPECT_EQ(renderEnglish(g.instruction), "All 12 steps recorded: open the Calibrate tab.");
    const ProcedureAssessment a = assessProcedure(tracker, ProcedureOptions{});
    EXPECT_EQ(a.held, 12);
    EXPECT_TRUE(a.identifiable) << renderEnglish(a.verdict);
}

TEST(PlanFile, TwoPassAndFiles) {
    ProcedurePlan plan;
    ASSERT_TRUE(parsePlan("two_pass yes\nstep x 0 0\nstep y 30 90\n", "p", &plan).ok());
    EXPECT_TRUE(plan.two_pass);
    EXPECT_EQ(plan.totalSteps(), 4);
    EXPECT_DOUBLE_EQ(plan.hold_s, ProcedurePlan{}.hold_s);  // what the file leaves out

    const auto dir = std::filesystem::temp_directory_path() / "tensorcal_test_plan_file";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "three.plan").string();
    std::ofstream(path) << kPlan;
    ASSERT_TRUE(loadPlanFile(path, &plan).ok());
    EXPECT_EQ(plan.steps.size(), 12u);
    const Status missing = loadPlanFile((dir / "none.plan").string(), &plan);
    EXPECT_EQ(missing.code, StatusCode::IoError);
    EXPECT_NE(missing.message.find("none.plan cannot be read: No such file"), std::string::npos)
        << missing.message;
    const Status folder = loadPlanFile(dir.string(), &plan);
    EXPECT_FALSE(folder.ok());
    EXPECT_NE(folder.message.find(dir.string()), std::string::npos) << folder.message;
    EXPECT_EQ(plan.steps.size(), 12u);  // a failed load leaves the plan as it was
    std::filesystem::remove_all(dir);
}

TEST(PlanFile, BadLinesAreNamedWithFileAndLine) {
    EXPECT_EQ(errorOf("step x 0 0\nstpe x 0 30\n"),
              "my.plan, line 2: unknown keyword 'stpe' (a line is hold_s, move_s, two_pass, "
              "tolerance_deg or step)");
    EXPECT_EQ(errorOf("tolerance_deg 0\nstep x 0 0\n"),
              "my.plan, line 1: tolerance_deg needs one angle in degrees above 0 and at most 45, "
              "got '0'");
    EXPECT_EQ(errorOf("# header\nstep z 0 0\n"),
              "my.plan, line 2: a step is 'step x|y TILT HEADING' (tilt axis, then degrees: tilt "
              "within 180, heading within 360), got 'step z 0 0'");
    EXPECT_NE(errorOf("step x 0\n").find("line 1: a step is"), std::string::npos);
    EXPECT_NE(errorOf("step x 0 30deg\n").find("got 'step x 0 30deg'"), std::string::npos);
    EXPECT_NE(errorOf("step x 200 0\n").find("line 1: a step is"), std::string::npos);
    EXPECT_NE(errorOf("step x nan 0\n").find("line 1: a step is"), std::string::npos);
    EXPECT_EQ(errorOf("hold_s 0\nstep x 0 0\n"),
              "my.plan, line 1: hold_s needs one number of seconds (hold_s above 0, move_s 0 or "
              "more), got '0'");
    EXPECT_NE(errorOf("move_s -1\n").find("line 1: move_s needs"), std::string::npos);
    EXPECT_EQ(errorOf("\n\ntwo_pass maybe\n"),
              "my.plan, line 3: two_pass needs yes or no, got 'maybe'");
    EXPECT_EQ(errorOf("# only a comment\nhold_s 2\n"),
              "my.plan lists no step (a line 'step x 0 0' is one)");
    EXPECT_EQ(errorOf(""), "my.plan lists no step (a line 'step x 0 0' is one)");
}
