#pragma once
/// The JSON files the apps write and collect (summary.json, run.json, scour_sweep's status.json),
/// read and nested with nlohmann-json: objects keep their members in file order (ordered_json).
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sph/io/text_output.hpp>
#include <string>
#include <string_view>

namespace sph::apps {

using Json = nlohmann::ordered_json;

/// The JSON file at `path`, or nullptr if it is absent, unreadable or not valid JSON (a file
/// that a killed process left half-written counts as absent).
inline std::unique_ptr<Json> read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  Json j = Json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return nullptr;
  return std::make_unique<Json>(std::move(j));
}

/// The member `key` of an object, nullptr if `j` is null, not an object or has no such member.
inline const Json* member(const Json* j, std::string_view key) {
  if (!j || !j->is_object()) return nullptr;
  const auto it = j->find(key);
  return it == j->end() ? nullptr : &*it;
}

/// A number, NaN if `j` is null or not a number.
inline double number_or_nan(const Json* j) {
  return j && j->is_number() ? j->get<double>() : std::nan("");
}

/// A string, "" if `j` is null or not a string.
inline std::string string_or_empty(const Json* j) {
  return j && j->is_string() ? j->get<std::string>() : std::string();
}

/// True if `j` is the boolean true.
inline bool is_true(const Json* j) { return j && j->is_boolean() && j->get<bool>(); }

/// The value of a flat record built with the library's io::JsonObject, to nest in another.
inline Json json_of(const sph::io::JsonObject& o) { return Json::parse(o.str()); }

/// Sets member `key` of `o` to the JSON value `v` (an array, an object, a nested record).
inline void set_json(sph::io::JsonObject& o, const std::string& key, const Json& v) {
  o.set_raw(key, v.dump(-1, ' ', false, Json::error_handler_t::replace));
}

}  // namespace sph::apps
