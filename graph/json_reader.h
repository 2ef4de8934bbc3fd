// Checked access to a parsed JSON document: each accessor returns the value or throws InputError
// "<source>: <where>: <why>", so every reader of a regrasp format words its errors alike.
#pragma once

#include "core/rational.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iosfwd>
#include <string>

namespace regrasp {

class JsonReader {
 public:
  using json = nlohmann::json;

  // `source` names the document in every message (usually its path).
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  // Parses a whole document; on a syntax error throws InputError "<source>: not valid JSON: <why>".
  json parse(std::istream& in) const;

  [[noreturn]] void fail(const std::string& where, const std::string& why) const;

  // The value under `key` of the object `parent`, then the same checked to be an object or an array.
  const json& member(const json& parent, const char* key, const std::string& where) const;
  const json& object(const json& parent, const char* key, const std::string& where) const;
  const json& array(const json& parent, const char* key, const std::string& where) const;

  std::string text(const json& v, const std::string& where) const;
  std::uint64_t count(const json& v, const std::string& where) const;
  // A count in [low, high].
  std::size_t count_in(const json& v, const std::string& where, std::size_t low, std::size_t high) const;
  // An exact rational written as a string ("1/5", "-3", "0.25").
  Rational rational(const json& v, const std::string& where) const;

  // Names of nested places: path("a", "b") is "a.b" (or "b" at the top), index("a", 2) is "a[2]".
  static std::string path(const std::string& where, const std::string& key);
  static std::string index(const std::string& where, std::size_t i);

 private:
  std::string source_;
};

}  // namespace regrasp
