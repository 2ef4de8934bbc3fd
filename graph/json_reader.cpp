#include "graph/json_reader.h"

#include "core/errors.h"

#include <istream>

namespace regrasp {

using json = JsonReader::json;

json JsonReader::parse(std::istream& in) const {
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    std::size_t tag = what.find("] ");  // drop nlohmann's "[json.exception.parse_error.101] " prefix
    throw InputError(source_ + ": not valid JSON: " + (tag == std::string::npos ? what : what.substr(tag + 2)));
  }
}

void JsonReader::fail(const std::string& where, const std::string& why) const {
  throw InputError(source_ + ": " + where + ": " + why);
}

const json& JsonReader::member(const json& parent, const char* key, const std::string& where) const {
  if (!parent.is_object() || !parent.contains(key)) fail(where, std::string("missing key '") + key + "'");
  return parent.at(key);
}

const json& JsonReader::object(const json& parent, const char* key, const std::string& where) const {
  const json& v = member(parent, key, where);
  if (!v.is_object()) fail(path(where, key), "expected an object");
  return v;
}

const json& JsonReader::array(const json& parent, const char* key, const std::string& where) const {
  const json& v = member(parent, key, where);
  if (!v.is_array()) fail(path(where, key), "expected an array");
  return v;
}

std::string JsonReader::text(const json& v, const std::string& where) const {
  if (!v.is_string()) fail(where, "expected a string");
  return v.get<std::string>();
}

std::uint64_t JsonReader::count(const json& v, const std::string& where) const {
  if (!v.is_number_unsigned()) fail(where, "expected a non-negative integer");
  return v.get<std::uint64_t>();
}

std::size_t JsonReader::count_in(const json& v, const std::string& where, std::size_t low, std::size_t high) const {
  if (!v.is_number_unsigned() || v.get<std::size_t>() < low || v.get<std::size_t>() > high)
    fail(where, "expected an integer from " + std::to_string(low) + " to " + std::to_string(high));
  return v.get<std::size_t>();
}

Rational JsonReader::rational(const json& v, const std::string& where) const {
  std::string t = text(v, where);
  std::optional<Rational> q = parse_rational(t);
  if (!q) fail(where, "'" + t + "' is not an exact rational");
  return *q;
}

std::string JsonReader::path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

std::string JsonReader::index(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

}  // namespace regrasp
