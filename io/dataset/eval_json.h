// graspscope: io/dataset/eval_json.h — the JSON of the AP decomposition, shared by the results
// file (eval_results.cpp) and the shard manifests (shard_manifest.cpp), so a merged run reads
// back what the unsharded run wrote.
#pragma once

#include <map>
#include <nlohmann/json.hpp>

#include "engine/eval/ap_decomposition.h"

namespace graspscope::io {

/// {"earned": [6], "lost": {"collision": [6], "empty": [6], "no_contact": [6],
///  "no_force_closure": [6], "unfilled": [6]}}: fractions, one per friction of the run.
nlohmann::json apShareJson(const ApShare& share);
ApShare apShareFromJson(const nlohmann::json& j);
/// [{"model_id": m, "decomposition": {...}}, ...] in model-id order.
nlohmann::json objectSharesJson(const std::map<int, ApShare>& objects);
std::map<int, ApShare> objectSharesFromJson(const nlohmann::json& j);

}  // namespace graspscope::io
