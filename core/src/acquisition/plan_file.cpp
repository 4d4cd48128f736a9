// SPDX-License-Identifier: GPL-3.0-or-later
// Custom turntable plans from a small text file (docs/formats.md): one keyword per line,
// the steps in the order the operator turns the table.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {

constexpr std::size_t kMaxPlanBytes = 1 << 20;  // a plan is a few hundred lines
constexpr int kMaxPlanSteps = 10000;

bool number(const std::string& word, double* out) {
    if (word.empty()) return false;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(word.c_str(), &end);
    if (errno != 0 || end != word.c_str() + word.size() || !std::isfinite(v)) return false;
    *out = v;
    return true;
}

Status badLine(const std::string& name, std::int64_t line, Message reason) {
    return Status::error(
        StatusCode::BadInput,
        makeMessage(MessageCode::PlanBadLine,
                    {MessageArg::str("file", name), MessageArg::count("line", line),
                     MessageArg::nested("reason", {std::move(reason)})}));
}

}  // namespace

Status parsePlan(std::string_view text, const std::string& name, ProcedurePlan* out) {
    ProcedurePlan plan;
    plan.steps.clear();
    std::istringstream in{std::string(text)};
    std::string raw;
    std::int64_t line = 0;
    while (std::getline(in, raw)) {
        ++line;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        const std::string content = raw.substr(0, raw.find('#'));
        std::istringstream words(content);
        std::vector<std::string> w;
        for (std::string word; words >> word;) w.push_back(word);
        if (w.empty()) continue;
        const std::string& key = w[0];
        auto rest = [&] { return content.substr(content.find(key) + key.size()); };
        auto trimmed = [](std::string s) {
            const auto b = s.find_first_not_of(" \t");
            const auto e = s.find_last_not_of(" \t");
            return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
        };
        if (key == "hold_s" || key == "move_s") {
            double v = 0.0;
            const bool ok =
                w.size() == 2 && number(w[1], &v) && (key == "hold_s" ? v > 0.0 : v >= 0.0);
            if (!ok)
                return badLine(name, line,
                               makeMessage(MessageCode::PlanBadSeconds,
                                           {MessageArg::str("key", key),
                                            MessageArg::str("text", trimmed(rest()))}));
            (key == "hold_s" ? plan.hold_s : plan.move_s) = v;
        } else if (key == "tolerance_deg") {
            double v = 0.0;
            if (w.size() != 2 || !number(w[1], &v) || !(v > 0.0 && v <= 45.0))
                return badLine(name, line,
                               makeMessage(MessageCode::PlanBadTolerance,
                                           {MessageArg::str("text", trimmed(rest()))}));
            plan.tolerance_deg = v;
        } else if (key == "two_pass") {
            if (w.size() != 2 || (w[1] != "yes" && w[1] != "no"))
                return badLine(name, line,
                               makeMessage(MessageCode::PlanBadYesNo,
                                           {MessageArg::str("text", trimmed(rest()))}));
            plan.two_pass = w[1] == "yes";
        } else if (key == "step") {
            TurntableStep s;
            const bool ok = w.size() == 4 && (w[1] == "x" || w[1] == "y") &&
                            number(w[2], &s.tilt_deg) && number(w[3], &s.heading_deg) &&
                            std::abs(s.tilt_deg) <= 180.0 && std::abs(s.heading_deg) <= 360.0;
            if (!ok)
                return badLine(name, line,
                               makeMessage(MessageCode::PlanBadStep,
                                           {MessageArg::str("text", trimmed(content))}));
            if (static_cast<int>(plan.steps.size()) >= kMaxPlanSteps)
                return badLine(name, line,
                               makeMessage(MessageCode::PlanTooManySteps,
                                           {MessageArg::count("max", kMaxPlanSteps)}));
            s.tilt_axis = w[1] == "y" ? 1 : 0;
            plan.steps.push_back(s);
        } else {
            return badLine(name, line,
                           makeMessage(MessageCode::PlanUnknownKeyword,
                                       {MessageArg::str("word", key.substr(0, 40))}));
        }
    }
    if (plan.steps.empty())
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::PlanNoSteps,
                                                               {MessageArg::str("file", name)}));
    *out = std::move(plan);
    return Status::success();
}

Status loadPlanFile(const std::string& path, ProcedurePlan* out) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Status::error(StatusCode::IoError,
                             makeMessage(MessageCode::PlanCannotRead,
                                         {MessageArg::str("file", path),
                                          MessageArg::str("reason", std::strerror(errno))}));
    std::string text(kMaxPlanBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad())  // a directory opens, then fails to read
        return Status::error(StatusCode::IoError,
                             makeMessage(MessageCode::PlanCannotRead,
                                         {MessageArg::str("file", path),
                                          MessageArg::str("reason", std::strerror(errno))}));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxPlanBytes)
        return Status::error(StatusCode::BadInput,
                             makeMessage(MessageCode::PlanTooLarge,
                                         {MessageArg::str("file", path),
                                          MessageArg::count("max_kB", kMaxPlanBytes / 1024)}));
    return parsePlan(text, path, out);
}

}  // namespace tensorcal
