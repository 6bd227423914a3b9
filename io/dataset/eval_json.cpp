// graspscope: io/dataset/eval_json.cpp
#include "io/dataset/eval_json.h"

namespace graspscope::io {
using nlohmann::json;

json apShareJson(const ApShare& share) {
  json lost = json::object();
  for (std::size_t c = 0; c < kLossCauseCount; ++c)
    lost[lossCauseName(static_cast<LossCause>(c))] = share.lost[c];
  return {{"earned", share.earned}, {"lost", lost}};
}

ApShare apShareFromJson(const json& j) {
  ApShare s;
  s.earned = j.at("earned").get<std::array<double, 6>>();
  for (std::size_t c = 0; c < kLossCauseCount; ++c)
    s.lost[c] =
        j.at("lost").at(lossCauseName(static_cast<LossCause>(c))).get<std::array<double, 6>>();
  return s;
}

json objectSharesJson(const std::map<int, ApShare>& objects) {
  json out = json::array();
  for (const auto& [model, share] : objects)
    out.push_back({{"model_id", model}, {"decomposition", apShareJson(share)}});
  return out;
}

std::map<int, ApShare> objectSharesFromJson(const json& j) {
  std::map<int, ApShare> out;
  for (const json& o : j)
    out[o.at("model_id").get<int>()] = apShareFromJson(o.at("decomposition"));
  return out;
}

}  // namespace graspscope::io
