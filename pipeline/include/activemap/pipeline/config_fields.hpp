#pragma once
// Reading and writing an options struct from its one list of fields. A struct lists its
// fields once, in a function template
//   template <class V> void visit_fields(Options& o, V& v) { v("seed", o.seed); ... }
// (nested structs with v.nested("name", o.sub), which have their own to_json / apply_yaml),
// and gets
//   write_fields(o)             -> a JSON object (run.json's "config")
//   read_fields(map, file, &o)  -> sets the fields a YAML mapping names
// Reading checks types (file:line of the first problem), refuses unknown keys (listing the
// known ones) and leaves `o` unchanged unless the whole mapping reads.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

class JsonFieldWriter {
 public:
  nlohmann::json j = nlohmann::json::object();
  template <class T>
  void operator()(const char* key, const T& value) {
    j[key] = value;
  }
  void operator()(const char* key, const std::filesystem::path& p) { j[key] = p.string(); }
  template <class T>
  void operator()(const char* key, const std::optional<T>& v) {
    if (!v) {
      j[key] = nullptr;
      return;
    }
    JsonFieldWriter w;
    w(key, *v);
    j[key] = w.j[key];
  }
  void operator()(const char* key, const Eigen::Vector3d& v) { j[key] = {v.x(), v.y(), v.z()}; }
  template <class Sub>
  void nested(const char* key, Sub& sub);
};

class YamlFieldReader {
 public:
  YamlFieldReader(const YAML::Node& map, std::string file) : map_(map), file_(std::move(file)) {}
  const Status& status() const { return status_; }

  void operator()(const char* key, std::string& v) {
    if (auto n = take(key)) scalar(*n, key, &v, "a string");
  }
  void operator()(const char* key, std::filesystem::path& v) {
    std::string s;
    if (auto n = take(key); n && scalar(*n, key, &s, "a path")) v = s;
  }
  void operator()(const char* key, bool& v) {
    if (auto n = take(key)) scalar(*n, key, &v, "true or false");
  }
  void operator()(const char* key, int& v) {
    if (auto n = take(key)) scalar(*n, key, &v, "an integer");
  }
  void operator()(const char* key, uint64_t& v) {
    auto n = take(key);
    if (!n) return;
    if (n->IsScalar() && !n->Scalar().empty() && n->Scalar()[0] == '-') return fail(*n, key, "expected an integer >= 0");
    scalar(*n, key, &v, "an integer >= 0");
  }
  void operator()(const char* key, double& v) {
    auto n = take(key);
    if (n && scalar(*n, key, &v, "a number") && !std::isfinite(v)) fail(*n, key, "expected a finite number");
  }
  void operator()(const char* key, Eigen::Vector3d& v) {
    auto n = take(key);
    if (!n) return;
    if (!n->IsSequence() || n->size() != 3) return fail(*n, key, "expected [x, y, z]");
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i)
      if (!scalar((*n)[i], key, &x[i], "a number")) return;
    if (!x.allFinite()) return fail(*n, key, "expected finite numbers");
    v = x;
  }
  // An optional field: null clears it, a value sets it.
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    known_.insert(key);
    if (!status_.ok()) return;
    const YAML::Node n = map_[key];
    if (!n.IsDefined()) return;
    if (n.IsNull()) {
      v.reset();
      return;
    }
    T x = v ? *v : zero<T>();
    YAML::Node one;
    one[key] = n;
    YamlFieldReader sub(one, file_);
    sub(key, x);
    if (!sub.status().ok()) {
      status_ = sub.status();
      return;
    }
    v = x;
  }
  template <class Sub>
  void nested(const char* key, Sub& sub);

  // After the visit: the first key no field asked for is an error.
  void refuse_unknown_keys() {
    if (!status_.ok()) return;
    for (const auto& kv : map_) {
      const std::string k = kv.first.as<std::string>("");
      if (known_.count(k)) continue;
      std::string list;
      for (const auto& name : known_) list += (list.empty() ? "" : ", ") + name;
      fail(kv.first, k.c_str(), "unknown key (known: " + list + ")");
      return;
    }
  }

 private:
  template <class T>
  static T zero() {
    if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>)
      return T::Zero();
    else
      return T{};
  }
  std::optional<YAML::Node> take(const char* key) {
    known_.insert(key);
    if (!status_.ok()) return std::nullopt;
    const YAML::Node n = map_[key];
    if (!n.IsDefined() || n.IsNull()) return std::nullopt;
    return n;
  }
  void fail(const YAML::Node& n, const char* key, const std::string& why) {
    status_ = Status::bad_input(file_ + ":" + std::to_string(n.Mark().line + 1) + ": " + key + ": " + why);
  }
  template <class T>
  bool scalar(const YAML::Node& n, const char* key, T* out, const char* expected) {
    if (!n.IsScalar()) {
      fail(n, key, std::string("expected ") + expected);
      return false;
    }
    try {
      *out = n.as<T>();
      return true;
    } catch (const YAML::Exception&) {
      fail(n, key, std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
      return false;
    }
  }

  YAML::Node map_;
  std::string file_;
  Status status_;
  std::set<std::string> known_;
};

template <class Options>
nlohmann::json write_fields(const Options& o) {
  JsonFieldWriter w;
  visit_fields(const_cast<Options&>(o), w);  // the writer only reads
  return w.j;
}

// Sets the fields `map` names (then o.validate(), when the struct has one, must pass).
template <class Options>
Status read_fields(const YAML::Node& map, const std::string& file, Options* o) {
  if (!map.IsMap())
    return Status::bad_input(file + ":" + std::to_string(map.Mark().line + 1) + ": expected a mapping of options");
  Options copy = *o;
  YamlFieldReader r(map, file);
  visit_fields(copy, r);
  r.refuse_unknown_keys();
  if (!r.status().ok()) return r.status();
  if constexpr (requires(const Options& c, std::string* w) { c.validate(w); }) {
    std::string why;
    if (!copy.validate(&why)) return Status::bad_input(file + ": " + why);
  }
  *o = std::move(copy);
  return {};
}

// A nested options struct is written and read by its own to_json / apply_yaml (found by
// argument-dependent lookup: pipeline/options_io.hpp for the sessions' options).
template <class Sub>
void JsonFieldWriter::nested(const char* key, Sub& sub) {
  j[key] = to_json(sub);
}

template <class Sub>
void YamlFieldReader::nested(const char* key, Sub& sub) {
  known_.insert(key);
  if (!status_.ok()) return;
  const YAML::Node n = map_[key];
  if (!n.IsDefined() || n.IsNull()) return;
  status_ = apply_yaml(n, file_, &sub);
}

}  // namespace activemap::pipeline
