// Field tables: one function per config struct lists its YAML keys, each with its constraint and
// meaning, and three visitors walk it: ReadFields (YAML -> struct, rejecting out-of-range values
// and unknown keys), WriteFields (struct -> YAML, every field explicit) and ListFields (rows of
// key, value, constraint, meaning: `hmloco env-info --fields`). A struct's defaults are its member
// initializers and nothing else; a table is written once, as
//
//   template <typename V> void Fields(V& v, SimConfig& c) {
//     v.Field("dt", &c.dt, Range{1e-5, 0.1}, "physics step (s)");
//     v.Section("noise", [&](auto& n) { Fields(n, c.noise); });
//     v.Check("dt", [&c] { return c.dt > 0 ? "" : "must be positive"; });
//   }
//
// Field types: bool, int, unsigned, double, std::string, std::vector<std::string>,
// std::vector<int>, std::vector<double> (with Length). Checks (cross-field rules) run only when
// reading, after the fields before them. Lists of structs: v.List(key, &vector, element_fields).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/config/config_reader.h"

namespace hmloco::app {

// Constraints of a field.
struct Any {};                         // every value of the type
struct Range {                         // a closed interval (ints: the same bounds)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};
struct OneOf {                         // a string among these
  std::vector<std::string> choices;
};
struct Length {                        // a list of exactly n numbers (std::vector<double>)
  size_t n = 0;
};
// A list of structs whose entries must differ in one string member (e.g. joint names).
template <typename E>
struct UniqueBy {
  const char* key = nullptr;            // the member's YAML key, for the error
  std::string E::*member = nullptr;
};

std::string ConstraintText(const Any&);
std::string ConstraintText(const Range& r);
std::string ConstraintText(const OneOf& c);
std::string ConstraintText(const Length& l);

// The shortest text that reads back as exactly v (0.005, not 0.0050000000000000001).
std::string ShortestText(double v);

// A field's value as text (YAML flow style for lists).
template <typename T>
std::string ValueText(const T& v) {
  if constexpr (std::is_same_v<T, double>) {
    return ShortestText(v);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + ShortestText(x);
    return "[" + s + "]";
  } else {
    YAML::Emitter e;
    e << YAML::Flow << YAML::Node(v);
    return e.c_str();
  }
}

// YAML -> struct through the table (see the top of this file).
class ReadFields {
 public:
  explicit ReadFields(ConfigReader& reader) : r_(reader) {}

  template <typename T, typename C>
  void Field(const std::string& key, T* value, const C& constraint, const char* /*meaning*/) {
    if constexpr (std::is_same_v<C, OneOf>) {
      static_assert(std::is_same_v<T, std::string>, "OneOf constrains strings");
      r_.GetChoice(key, value, constraint.choices);
    } else if constexpr (std::is_same_v<C, Range> && std::is_same_v<T, double>) {
      r_.Get(key, value, constraint.min, constraint.max);
    } else if constexpr (std::is_same_v<C, Range> && std::is_same_v<T, int>) {
      r_.Get(key, value, ClampToInt(constraint.min), ClampToInt(constraint.max));
    } else if constexpr (std::is_same_v<C, Length>) {
      static_assert(std::is_same_v<T, std::vector<double>>, "Length constrains number lists");
      ReadNumbers(key, constraint.n, value);
    } else {
      static_assert(std::is_same_v<C, Any>, "Range constrains int and double fields");
      r_.Get(key, value);
    }
  }
  template <typename F>
  void Section(const std::string& key, F fields) {
    ConfigReader child = r_.Child(key);
    ReadFields v(child);
    fields(v);
    child.Finish();
  }
  template <typename E, typename F>
  void List(const std::string& key, std::vector<E>* items, F element_fields,
            const char* /*meaning*/, UniqueBy<E> unique = {}) {
    if (!r_.Has(key)) return;
    items->clear();
    r_.ForEach(key, [&](ConfigReader& element, int) {
      E item;
      ReadFields v(element);
      element_fields(v, item);
      for (size_t k = 0; unique.member != nullptr && k < items->size(); ++k) {
        if ((*items)[k].*unique.member == item.*unique.member) {
          element.Fail(unique.key, "'" + item.*unique.member + "' is listed twice (first as " +
                                       key + "[" + std::to_string(k) + "])");
        }
      }
      items->push_back(item);
    });
  }
  // A rule over fields read so far: check() returns "" or what is wrong with `key`.
  template <typename F>
  void Check(const std::string& key, F check) {
    const std::string error = check();
    if (!error.empty()) r_.Fail(key, error);
  }
  void Retired(const std::string& key, const std::string& why) { r_.Retired(key, why); }

 private:
  void ReadNumbers(const std::string& key, size_t n, std::vector<double>* out) {
    if (!r_.Has(key)) return;
    const YAML::Node node = r_.Raw(key);
    const std::string expected = "expected a list of " + std::to_string(n) + " numbers";
    if (!node.IsSequence() || node.size() != n) r_.Fail(key, expected);
    std::vector<double> values(n);
    try {
      for (size_t i = 0; i < n; ++i) values[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      r_.Fail(key, expected);
    }
    *out = values;
  }
  static int ClampToInt(double x) {
    if (x <= std::numeric_limits<int>::min()) return std::numeric_limits<int>::min();
    if (x >= std::numeric_limits<int>::max()) return std::numeric_limits<int>::max();
    return static_cast<int>(std::lround(x));
  }
  ConfigReader& r_;
};

// struct -> YAML: every field of the table, explicit.
class WriteFields {
 public:
  explicit WriteFields(YAML::Node node) : node_(std::move(node)) {}

  template <typename T, typename C>
  void Field(const std::string& key, T* value, const C&, const char*) {
    if constexpr (std::is_same_v<T, double>) {
      node_[key] = ShortestText(*value);  // a plain scalar that reads back as the same double
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      YAML::Node list(YAML::NodeType::Sequence);
      for (double x : *value) list.push_back(ShortestText(x));
      list.SetStyle(YAML::EmitterStyle::Flow);
      node_[key] = list;
    } else {
      node_[key] = *value;
    }
  }
  template <typename F>
  void Section(const std::string& key, F fields) {
    YAML::Node child(YAML::NodeType::Map);
    WriteFields v(child);
    fields(v);
    node_[key] = child;
  }
  template <typename E, typename F>
  void List(const std::string& key, std::vector<E>* items, F element_fields, const char*,
            UniqueBy<E> = {}) {
    YAML::Node sequence(YAML::NodeType::Sequence);
    for (E& item : *items) {
      YAML::Node element(YAML::NodeType::Map);
      WriteFields v(element);
      element_fields(v, item);
      sequence.push_back(element);
    }
    node_[key] = sequence;
  }
  template <typename F>
  void Check(const std::string&, F) {}
  void Retired(const std::string&, const std::string&) {}

 private:
  YAML::Node node_;
};

// One row per field: `hmloco env-info --fields`, and the tests that compare configs field by field.
struct FieldRow {
  std::string key;         // dotted path, e.g. "terrain.step_max"
  std::string type;        // bool | int | unsigned | number | string | strings | ints | numbers | list
  std::string value;       // ValueText; a list of structs: "N entries"
  std::string constraint;  // ConstraintText
  std::string meaning;
};

class ListFields {
 public:
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, bool>) return "bool";
    if constexpr (std::is_same_v<T, int>) return "int";
    if constexpr (std::is_same_v<T, unsigned>) return "unsigned";
    if constexpr (std::is_same_v<T, double>) return "number";
    if constexpr (std::is_same_v<T, std::string>) return "string";
    if constexpr (std::is_same_v<T, std::vector<std::string>>) return "strings";
    if constexpr (std::is_same_v<T, std::vector<int>>) return "ints";
    if constexpr (std::is_same_v<T, std::vector<double>>) return "numbers";
    return "?";
  }

  explicit ListFields(std::vector<FieldRow>* rows, std::string prefix = "")
      : rows_(rows), prefix_(std::move(prefix)) {}

  template <typename T, typename C>
  void Field(const std::string& key, T* value, const C& constraint, const char* meaning) {
    rows_->push_back(
        {prefix_ + key, TypeName<T>(), ValueText(*value), ConstraintText(constraint), meaning});
  }
  template <typename F>
  void Section(const std::string& key, F fields) {
    ListFields v(rows_, prefix_ + key + ".");
    fields(v);
  }
  template <typename E, typename F>
  void List(const std::string& key, std::vector<E>* items, F, const char* meaning,
            UniqueBy<E> = {}) {
    rows_->push_back(
        {prefix_ + key, "list", std::to_string(items->size()) + " entries", "", meaning});
  }
  template <typename F>
  void Check(const std::string&, F) {}
  void Retired(const std::string&, const std::string&) {}

 private:
  std::vector<FieldRow>* rows_;
  std::string prefix_;
};

}  // namespace hmloco::app
