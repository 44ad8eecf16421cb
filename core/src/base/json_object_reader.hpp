// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading one JSON object of a design file with messages that name the file, the key path and
// what was expected, and with every unknown key an error. Internal to the core (the design file's
// reader, the structures' entries, the tour file).
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"

namespace resetlab::detail {

using nlohmann::json;

inline const char* typeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

// Reads one JSON object, remembering its key path for messages and which keys were used.
class ObjectReader {
public:
  /// `schema` names the format an unknown key is checked against.
  ObjectReader(const json& j, std::string path, std::string source, std::string schema = "resetlab.design/1")
      : j_(j), path_(std::move(path)), source_(std::move(source)), schema_(std::move(schema)) {
    if (!j_.is_object()) error(path_.empty() ? "the file's top level" : path_, "an object", typeName(j_));
  }

  [[noreturn]] void error(const std::string& key, const std::string& expected, const std::string& got) const {
    throw InputError(source_ + ": " + key + " must be " + expected + ", got " + got);
  }

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  bool has(const std::string& k) const { return j_.contains(k); }

  const json& raw(const std::string& k) {
    used_.insert(k);
    return j_.at(k);
  }

  double number(const std::string& k, double fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_number()) error(key(k), "a number", typeName(v));
    return v.get<double>();
  }

  long long integer(const std::string& k, long long fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_number_integer() && !v.is_number_unsigned()) {
      if (v.is_number()) error(key(k), "a whole number", v.dump());
      error(key(k), "a whole number", typeName(v));
    }
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 9007199254740991ULL) error(key(k), "<= 2^53", v.dump());
    return v.get<long long>();
  }

  bool boolean(const std::string& k, bool fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_boolean()) error(key(k), "true or false", typeName(v));
    return v.get<bool>();
  }

  std::string string(const std::string& k, const std::string& fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_string()) error(key(k), "a string", typeName(v));
    return v.get<std::string>();
  }

  std::string requiredString(const std::string& k) {
    if (!has(k)) error(key(k), "present", "nothing");
    return string(k, "");
  }

  std::string choice(const std::string& k, const std::string& fallback, std::initializer_list<const char*> options) {
    return choice(k, fallback, std::vector<std::string>(options.begin(), options.end()));
  }

  std::string choice(const std::string& k, const std::string& fallback, const std::vector<std::string>& options) {
    const std::string v = string(k, fallback);
    std::string list;
    for (const std::string& o : options) {
      if (v == o) return v;
      list += (list.empty() ? "" : ", ") + std::string("\"") + o + "\"";
    }
    error(key(k), "one of " + list, "\"" + v + "\"");
  }

  ObjectReader child(const std::string& k) {
    static const json empty = json::object();
    return ObjectReader(has(k) ? raw(k) : empty, key(k), source_, schema_);
  }

  // Every key present must have been read; an unknown key is an error naming it.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key()))
        throw InputError(source_ + ": unknown key " + key(it.key()) + " (check its spelling against " + schema_ + ")");
    }
  }

  const std::string& source() const { return source_; }

private:
  const json& j_;
  std::string path_;
  std::string source_;
  std::string schema_;
  std::set<std::string> used_;
};


}  // namespace resetlab::detail
