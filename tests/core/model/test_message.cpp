// SPDX-License-Identifier: GPL-3.0-or-later
// Messages as data: the English catalogue fills placeholders from typed arguments exactly as
// the printf formats core used before (worked out by hand here), joins clauses, nests.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "tensorcal/message.h"
#include "tensorcal/status.h"

using namespace tensorcal;

TEST(Message, PlaceholdersTakeTheArgumentsFormats) {
    // %.3g, %f (std::to_string), an integer, text, and a missing argument left visible.
    Message m{MessageCode::Generic,
              Severity::Warning,
              {MessageArg::num("a", 1577.6049, "nT"), MessageArg::fixed("b", 55000.0, "nT"),
               MessageArg::count("n", 12), MessageArg::str("t", "P3[0][1]"),
               MessageArg::fixed("pct", 20.5, "%", 0)}};
    EXPECT_EQ(renderTemplate("{a} {b} {n} {t} {pct} {gone}", m),
              "1.58e+03 55000.000000 12 P3[0][1] 20 {gone}");  // %.0f rounds half to even
    EXPECT_EQ(renderTemplate("{n|sample|samples} {c|sample|samples}",
                             {MessageCode::Generic,
                              Severity::Info,
                              {MessageArg::count("n", 1), MessageArg::count("c", 2)}}),
              "sample samples");
    EXPECT_EQ(
        renderTemplate(
            "{x}", {MessageCode::Generic, Severity::Info, {MessageArg::num("x", std::nan(""))}}),
        "nan");
}

TEST(Message, EnglishIsTheOldWording) {
    EXPECT_EQ(renderEnglish(
                  makeMessage(MessageCode::CalLmIterationLimit, {MessageArg::count("max", 200)})),
              "LM stopped at the iteration limit (200)");
    EXPECT_EQ(renderEnglish(makeMessage(
                  MessageCode::PosPoorlyDetermined,
                  {MessageArg::num("sd", 1.1834, "m"), MessageArg::num("distance", 0.10249, "m")})),
              "position poorly determined: sd 1.18 m at 0.102 m");
    EXPECT_EQ(makeMessage(MessageCode::CalTooFewSamples).severity, Severity::Error);
}

TEST(Message, ClausesJoinAndContinuationsFollowDirectly) {
    const std::vector<Message> verdict = {
        makeMessage(MessageCode::CalSensorNotDetermined,
                    {MessageArg::str("sensor", "3"), MessageArg::str("names", "Q3[0]")}),
        makeMessage(MessageCode::CalNotDetermined, {MessageArg::str("names", "c")}),
        makeMessage(MessageCode::CalRank,
                    {MessageArg::count("rank", 23), MessageArg::count("p", 25)})};
    EXPECT_TRUE(isContinuation(MessageCode::CalRank));
    EXPECT_FALSE(isContinuation(MessageCode::CalNotDetermined));
    EXPECT_EQ(joinEnglish(verdict),
              "sensor 3: Q3[0] not determined; c not determined (rank 23 of 25)");
    // Nested: the status holds the verdict itself, not its English.
    const Status st = Status::error(
        StatusCode::NotIdentifiable,
        makeMessage(MessageCode::CalNotIdentifiable, {MessageArg::nested("verdict", verdict)}));
    EXPECT_EQ(st.message, "not identifiable: " + joinEnglish(verdict));
    ASSERT_TRUE(st.detail);
    EXPECT_EQ(st.detail->arg("verdict")->parts, verdict);
    EXPECT_EQ(messageOf(st), *st.detail);
    EXPECT_EQ(renderEnglish(messageOf(Status::error(StatusCode::BadInput, "free words"))),
              "free words");
}

TEST(Message, IdsAreUniqueAndRoundTrip) {
    std::set<std::string> ids;
    for (const MessageSpec& s : messageCatalogue()) {
        EXPECT_TRUE(ids.insert(s.id).second) << s.id;
        ASSERT_TRUE(codeFromId(s.id));
        EXPECT_EQ(*codeFromId(s.id), s.code);
        EXPECT_STREQ(codeId(s.code), s.id);
    }
    EXPECT_FALSE(codeFromId("no_such_code"));
}
