#pragma once
// One declaration per configuration key: name, type, default, unit, range and a one-line doc, bound to
// the member of a plain Config struct it sets. Loading, validation, `ddslam config list|explain` and
// the key tables of docs/configuration.md all come from these declarations. The default is the
// struct member's initializer; nothing else states it.
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "grid/geometry.hpp"
#include "keys/range.hpp"
#include "keys/reader.hpp"

namespace ddslam::keys {

// What a listing shows of one key.
struct KeyInfo {
  std::string name;           // path below the component's section, e.g. "matcher.sigma_xy_m"
  std::string type;           // real, integer, bool, text, topic, frame, choice, numbers, words, pose, map
  std::string default_value;  // as YAML writes it
  std::string unit;           // m, rad, s, ... ("" when the value has none)
  std::string range;          // "[0.01, 1]", "mapping | localization" ("" when anything of the type goes)
  std::string doc;            // one line
};

// One process's declared keys under its section (e.g. "tinyslam"), for listings and the docs.
struct ComponentKeys {
  std::string section;
  std::string summary;
  std::vector<KeyInfo> keys;
  // The first default outside its own declared range ("key: why"), which a test refuses.
  std::optional<std::string> default_out_of_range;
};

// Why a text value is refused, or nullopt when it is fine.
using TextCheck = std::function<std::optional<std::string>(const std::string&)>;
// A kind of text key: its type word in listings and its check (a topic name, a frame id).
struct TextKind {
  std::string type = "text";
  TextCheck check;
};

// "in [0, 1]" or ">= 1": the words after "must be".
inline std::string RangeWords(const Range& range) {
  return (std::isfinite(range.min) && std::isfinite(range.max) ? "in " : "") + range.Text();
}

// The text of a list of numbers: [0, 0.5, 1].
inline std::string FormatNumbers(const double* values, size_t count) {
  std::string text = "[";
  for (size_t i = 0; i < count; ++i) text += (i ? ", " : "") + FormatNumber(values[i]);
  return text + "]";
}

// The declared keys of one Config struct, in the order they are read.
template <typename C>
class KeySet {
 public:
  // One key: reads its value into a C (key: its path below the section), prints and checks a C's value.
  struct Entry {
    KeyInfo info;
    std::function<void(C&, const Reader&, const std::string&)> read;
    std::function<std::string(const C&)> show;
    std::function<std::optional<std::string>(const C&)> check;
    std::function<std::string*(C&)> text;  // a Text key's member (its kind: info.type); else empty
  };
  // A rule between keys, reported at `key` when it does not hold.
  struct Rule {
    std::string key;
    std::string why;
    std::function<bool(const C&)> holds;
  };

  // A number of any arithmetic type (an integer type reads whole numbers only).
  template <typename T>
  KeySet& Number(std::string name, T C::*member, Range range, std::string unit, std::string doc) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "Number is for numeric members");
    Entry e;
    e.info = {std::move(name), std::is_integral_v<T> ? "integer" : "real", "",
              std::move(unit), range.bounded() ? range.Text() : "",        std::move(doc)};
    e.read = [member, range](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      if constexpr (std::is_integral_v<T>) {
        int64_t v = 0;
        r.Read(key, v);
        if (!range.Contains(static_cast<double>(v)))
          r.Fail(key, "must be " + RangeWords(range) + ", got " + std::to_string(v));
        if (!FitsIn<T>(v))
          r.Fail(key, "must fit in " + std::to_string(sizeof(T) * 8) + " bits, got " + std::to_string(v));
        c.*member = static_cast<T>(v);
      } else {
        double v = 0;
        r.Read(key, v);
        if (!std::isfinite(v)) r.Fail(key, "must be a finite number, got " + FormatNumber(v));
        if (!range.Contains(v)) r.Fail(key, "must be " + RangeWords(range) + ", got " + FormatNumber(v));
        c.*member = static_cast<T>(v);
      }
    };
    e.show = [member](const C& c) {
      if constexpr (std::is_integral_v<T>) {
        return std::to_string(c.*member);
      } else {
        return FormatNumber(c.*member);
      }
    };
    e.check = [member, range](const C& c) -> std::optional<std::string> {
      const double v = static_cast<double>(c.*member);
      if (std::is_floating_point_v<T> && !std::isfinite(v)) return "must be a finite number";
      if (!range.Contains(v)) return "must be " + RangeWords(range);
      return std::nullopt;
    };
    return Add(std::move(e));
  }

  KeySet& Flag(std::string name, bool C::*member, std::string doc) {
    Entry e;
    e.info = {std::move(name), "bool", "", "", "", std::move(doc)};
    e.read = [member](C& c, const Reader& r, const std::string& key) { r.Read(key, c.*member); };
    e.show = [member](const C& c) { return std::string(c.*member ? "true" : "false"); };
    return Add(std::move(e));
  }

  KeySet& Text(std::string name, std::string C::*member, std::string doc, TextKind kind = {}) {
    Entry e;
    e.info = {std::move(name), kind.type, "", "", "", std::move(doc)};
    const TextCheck check = kind.check;
    e.read = [member, check](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      std::string v;
      r.Read(key, v);
      if (check) {
        if (auto why = check(v)) r.Fail(key, *why);
      }
      c.*member = std::move(v);
    };
    e.show = [member](const C& c) { return Quoted(c.*member); };
    if (check) e.check = [member, check](const C& c) { return check(c.*member); };
    e.text = [member](C& c) { return &(c.*member); };
    return Add(std::move(e));
  }

  // The members of `c` declared as Text keys of kind `type` ("topic", "frame"), sections included.
  std::vector<std::string*> TextsOfKind(C& c, const std::string& type) const {
    std::vector<std::string*> texts;
    for (const Entry& e : entries_) {
      if (e.text && e.info.type == type) texts.push_back(e.text(c));
    }
    return texts;
  }

  // One of a fixed set of words, each standing for a value of the member (an enum, a bool, ...).
  template <typename E>
  KeySet& Choice(std::string name, E C::*member, std::vector<std::pair<std::string, E>> words, std::string doc) {
    Entry e;
    std::string range, allowed;
    for (const auto& [word, value] : words) {
      range += (range.empty() ? "" : " | ") + word;
      allowed += (allowed.empty() ? "" : ", ") + word;
    }
    e.info = {std::move(name), "choice", "", "", range, std::move(doc)};
    e.read = [member, words, allowed](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      std::string text;
      r.Read(key, text);
      for (const auto& [word, value] : words) {
        if (word == text) {
          c.*member = value;
          return;
        }
      }
      r.Fail(key, "expected one of " + allowed + ", got '" + text + "'");
    };
    e.show = [member, words](const C& c) {
      for (const auto& [word, value] : words) {
        if (value == c.*member) return word;
      }
      return std::string("?");
    };
    return Add(std::move(e));
  }

  // A list of exactly N numbers, each in `element`.
  template <size_t N>
  KeySet& Numbers(std::string name, std::array<double, N> C::*member, Range element, std::string unit,
                  std::string doc) {
    return NumberList(
        std::move(name), N, element, std::move(unit), std::move(doc),
        [member](const C& c) { return std::vector<double>((c.*member).begin(), (c.*member).end()); },
        [member](C& c, const std::vector<double>& v) { std::copy(v.begin(), v.end(), (c.*member).begin()); });
  }
  KeySet& Numbers(std::string name, std::vector<double> C::*member, size_t size, Range element, std::string unit,
                  std::string doc) {
    return NumberList(
        std::move(name), size, element, std::move(unit), std::move(doc), [member](const C& c) { return c.*member; },
        [member](C& c, const std::vector<double>& v) { c.*member = v; });
  }

  // A list of numbers spread over several members, e.g. a mount [x_m, y_m, z_m, yaw_rad].
  KeySet& Numbers(std::string name, std::vector<double C::*> members, Range element, std::string unit,
                  std::string doc) {
    const size_t size = members.size();
    return NumberList(
        std::move(name), size, element, std::move(unit), std::move(doc),
        [members](const C& c) {
          std::vector<double> v;
          for (auto m : members) v.push_back(c.*m);
          return v;
        },
        [members](C& c, const std::vector<double>& v) {
          for (size_t i = 0; i < members.size(); ++i) c.*members[i] = v[i];
        });
  }

  // A list of words, each passing `kind`'s check.
  KeySet& Words(std::string name, std::vector<std::string> C::*member, std::string doc, TextKind kind = {}) {
    Entry e;
    e.info = {std::move(name), "words", "", "", kind.type == "text" ? "" : "each a " + kind.type, std::move(doc)};
    const TextCheck check = kind.check;
    e.read = [member, check](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      std::vector<std::string> v;
      r.Read(key, v);
      for (const auto& word : v) {
        if (!check) break;
        if (auto why = check(word)) r.Fail(key, "'" + word + "': " + *why);
      }
      c.*member = std::move(v);
    };
    e.show = [member](const C& c) {
      std::string text = "[";
      for (size_t i = 0; i < (c.*member).size(); ++i) text += (i ? ", " : "") + Quoted((c.*member)[i]);
      return text + "]";
    };
    return Add(std::move(e));
  }

  // A planar pose [x_m, y_m, yaw_rad].
  KeySet& Pose(std::string name, grid::Pose2 C::*member, std::string doc) {
    Entry e;
    e.info = {std::move(name), "pose", "", "m, m, rad", "", std::move(doc)};
    e.read = [member](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      c.*member = ReadPose(r, key, "expected three finite numbers [x_m, y_m, yaw_rad]");
    };
    e.show = [member](const C& c) { return ShowPose(c.*member); };
    return Add(std::move(e));
  }
  // A planar pose [x_m, y_m, yaw_rad], or [] for none.
  KeySet& OptionalPose(std::string name, std::optional<grid::Pose2> C::*member, std::string doc) {
    Entry e;
    e.info = {std::move(name), "pose or []", "", "m, m, rad", "", std::move(doc)};
    e.read = [member](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      std::vector<double> v;
      r.Read(key, v);
      if (v.empty()) {
        (c.*member).reset();
        return;
      }
      c.*member = ReadPose(r, key, "expected [] (unknown) or three finite numbers [x_m, y_m, yaw_rad]");
    };
    e.show = [member](const C& c) { return (c.*member) ? ShowPose(*(c.*member)) : std::string("[]"); };
    return Add(std::move(e));
  }

  // A key of its own shape: `info` says what it is (its default is filled in), `read` reads it.
  KeySet& Custom(KeyInfo info, std::function<void(C&, const Reader&, const std::string&)> read,
                 std::function<std::string(const C&)> show) {
    Entry e;
    e.info = std::move(info);
    e.read = std::move(read);
    e.show = std::move(show);
    return Add(std::move(e));
  }

  // The keys of a member struct under `name.`.
  template <typename S>
  KeySet& Section(const std::string& name, S C::*member, const KeySet<S>& keys) {
    return Nest(name + ".", member, keys);
  }
  // The keys of a member struct at this level.
  template <typename S>
  KeySet& Include(S C::*member, const KeySet<S>& keys) {
    return Nest("", member, keys);
  }

  // A rule between keys: when `holds` is false, loading fails at `key` with `why`.
  KeySet& Require(std::string key, std::string why, std::function<bool(const C&)> holds) {
    rules_.push_back({std::move(key), std::move(why), std::move(holds)});
    return *this;
  }
  // A setting derived from the others after they are read and checked.
  KeySet& Then(std::function<void(C&)> derive) {
    derives_.push_back(std::move(derive));
    return *this;
  }

  // Reads every key `reader` has, checks the rules, then derives; throws through reader.Fail.
  void Read(C& c, const Reader& reader) const {
    for (const Entry& e : entries_) e.read(c, reader, e.info.name);
    for (const Rule& rule : rules_) {
      if (!rule.holds(c)) reader.Fail(rule.key, rule.why);
    }
    for (const auto& derive : derives_) derive(c);
  }

  // The first key whose value is outside its declaration (rules not asked), as "key: why".
  std::optional<std::string> FirstValueViolation(const C& c) const {
    for (const Entry& e : entries_) {
      if (!e.check) continue;
      if (auto why = e.check(c)) return e.info.name + ": " + *why;
    }
    return std::nullopt;
  }

  // The first key whose value or rule `c` breaks, as "key: why", or nullopt (for configs made in code).
  std::optional<std::string> FirstViolation(const C& c) const {
    for (const Entry& e : entries_) {
      if (!e.check) continue;
      if (auto why = e.check(c)) return e.info.name + ": " + *why;
    }
    for (const Rule& rule : rules_) {
      if (!rule.holds(c)) return rule.key + ": " + rule.why;
    }
    return std::nullopt;
  }
  // Throws std::invalid_argument("key: why") for the first broken key or rule.
  void Validate(const C& c) const {
    if (auto why = FirstViolation(c)) throw std::invalid_argument(*why);
  }

  // Every key with its default (the value a default-constructed C has).
  std::vector<KeyInfo> Describe() const {
    const C defaults{};
    std::vector<KeyInfo> infos;
    for (const Entry& e : entries_) {
      infos.push_back(e.info);
      infos.back().default_value = e.show(defaults);
    }
    return infos;
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const std::vector<Rule>& rules() const { return rules_; }
  const std::vector<std::function<void(C&)>>& derives() const { return derives_; }

 private:
  template <typename T>
  static bool FitsIn(int64_t v) {
    if constexpr (std::is_unsigned_v<T>) {
      return v >= 0 && static_cast<uint64_t>(v) <= std::numeric_limits<T>::max();
    } else {
      return v >= std::numeric_limits<T>::min() && v <= std::numeric_limits<T>::max();
    }
  }
  static std::string Quoted(const std::string& text) { return "\"" + text + "\""; }
  static std::string ShowPose(const grid::Pose2& p) {
    const double v[3] = {p.x_m, p.y_m, p.yaw_rad};
    return FormatNumbers(v, 3);
  }
  static grid::Pose2 ReadPose(const Reader& r, const std::string& key, const std::string& expected) {
    std::vector<double> v;
    r.Read(key, v);
    if (v.size() != 3) r.Fail(key, expected + ", got " + std::to_string(v.size()) + " numbers");
    return {v[0], v[1], v[2]};
  }

  KeySet& NumberList(std::string name, size_t size, Range element, std::string unit, std::string doc,
                     std::function<std::vector<double>(const C&)> get,
                     std::function<void(C&, const std::vector<double>&)> set) {
    Entry e;
    e.info = {std::move(name),
              std::to_string(size) + " numbers",
              "",
              std::move(unit),
              element.bounded() ? "each " + element.Text() : "",
              std::move(doc)};
    e.read = [size, element, set](C& c, const Reader& r, const std::string& key) {
      if (!r.Has(key)) return;
      std::vector<double> v;
      r.Read(key, v);
      if (v.size() != size) {
        r.Fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
      }
      for (double x : v) {
        if (!element.Contains(x)) r.Fail(key, "each must be " + RangeWords(element) + ", got " + FormatNumber(x));
      }
      set(c, v);
    };
    e.show = [get](const C& c) {
      const std::vector<double> v = get(c);
      return FormatNumbers(v.data(), v.size());
    };
    e.check = [get, element](const C& c) -> std::optional<std::string> {
      for (double x : get(c)) {
        if (!element.Contains(x)) return "each must be " + RangeWords(element);
      }
      return std::nullopt;
    };
    return Add(std::move(e));
  }

  template <typename S>
  KeySet& Nest(const std::string& prefix, S C::*member, const KeySet<S>& keys) {
    for (const auto& inner : keys.entries()) {
      Entry e;
      e.info = inner.info;
      e.info.name = prefix + inner.info.name;
      e.read = [member, read = inner.read](C& c, const Reader& r, const std::string& key) { read(c.*member, r, key); };
      e.show = [member, show = inner.show](const C& c) { return show(c.*member); };
      if (inner.check) e.check = [member, check = inner.check](const C& c) { return check(c.*member); };
      if (inner.text) e.text = [member, text = inner.text](C& c) { return text(c.*member); };
      entries_.push_back(std::move(e));
    }
    for (const auto& rule : keys.rules()) {
      rules_.push_back(
          {prefix + rule.key, rule.why, [member, holds = rule.holds](const C& c) { return holds(c.*member); }});
    }
    for (const auto& derive : keys.derives()) {
      derives_.push_back([member, derive](C& c) { derive(c.*member); });
    }
    return *this;
  }

  KeySet& Add(Entry e) {
    entries_.push_back(std::move(e));
    return *this;
  }

  std::vector<Entry> entries_;
  std::vector<Rule> rules_;
  std::vector<std::function<void(C&)>> derives_;
};

// A process's keys for listings: `keys` under `section`, their defaults those of a default C.
template <typename C>
ComponentKeys Declare(std::string section, std::string summary, const KeySet<C>& keys) {
  return {std::move(section), std::move(summary), keys.Describe(), keys.FirstValueViolation(C{})};
}

}  // namespace ddslam::keys
