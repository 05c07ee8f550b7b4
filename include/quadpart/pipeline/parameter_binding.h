//! \file parameter_binding.h
//! Typed parameter bindings: a run-time key (`Pipeline::set("eta", "0.3")`) bound to a
//! member of an algorithm's options struct, with the key's thesis symbol and section,
//! unit, range or choices and a one-line documentation. The default of a key is the
//! member's initialiser and nothing else: the run-time table of a pipeline (its keys,
//! ranges and effective values) is read from the bindings of its stages.
//!
//! A value given as text is parsed and validated once (`parse_parameter`, against the
//! key's `Parameter_info`) and converted once, by the binding, into the member.
//!
//! \code
//!   struct Stage_with_eta : quadpart::Bound_parameters<Stage_with_eta, quadpart::Flat_path_removal_options> {
//!     static const Bindings& bindings() {
//!       static const Bindings b = {{{"eta", "eta, 4.2.3", "cost", -HUGE_VAL, HUGE_VAL, "..."},
//!                                   &quadpart::Flat_path_removal_options::eta}};
//!       return b;
//!     }
//!     quadpart::Flat_path_removal_options options;
//!   };
//! \endcode
#ifndef QUADPART_PIPELINE_PARAMETER_BINDING_H
#define QUADPART_PIPELINE_PARAMETER_BINDING_H

#include <quadpart/exceptions.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! What a key's value is: a real number, an integer, one of a list of names, or a path.
enum class Parameter_kind { real, integer, choice, path };

//! The documentation of a key (no default: that is the bound member's initialiser).
struct Parameter_info {
  std::string key;
  std::string symbol;  //!< thesis symbol and section, e.g. "eta, 4.2.3"
  std::string unit;
  double min = -HUGE_VAL, max = HUGE_VAL;  //!< range of numbers (closed unless `min_open`/`max_open`)
  std::string help;                         //!< one line
  bool min_open = false, max_open = false;  //!< the end itself lies outside the range
  Parameter_kind kind = Parameter_kind::real;  //!< set by the binding from the member's type
  std::vector<std::string> choices;            //!< Parameter_kind::choice, set by the binding
};

//! A parsed and validated value of a key.
struct Parameter_value {
  Parameter_kind kind = Parameter_kind::real;
  double real = 0;
  long long integer = 0;
  std::string text;  //!< choice or path
};

namespace internal {
//! `text` with control characters shown as \xNN: a NUL would end an error message.
inline std::string printable(const std::string& text) {
  std::string shown;
  for (unsigned char c : text) {
    if (c >= 0x20 && c != 0x7f) {
      shown += static_cast<char>(c);
    } else {
      const char hex[] = "0123456789abcdef";
      shown += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return shown;
}

//! The shortest decimal text that reads back as `x`.
inline std::string shortest_number(double x) {
  char buffer[64];
  if (x == std::floor(x) && std::abs(x) <= 1e18) {  // whole numbers in full: 180, not 1.8e+02
    std::snprintf(buffer, sizeof buffer, "%.0f", x);
    return buffer;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  return buffer;
}
} // namespace internal

//! The range of a number key as text: "[0, 180)", "(0, 64]", "any real", ">= 0".
inline std::string range_text(const Parameter_info& p) {
  const bool integer = p.kind == Parameter_kind::integer;
  auto shortest_number = [integer](double x) {
    return integer ? std::to_string(static_cast<long long>(x)) : internal::shortest_number(x);
  };
  if (p.kind == Parameter_kind::choice) {
    std::string list;
    for (const std::string& c : p.choices) list += (list.empty() ? "" : ", ") + c;
    return list;
  }
  if (p.kind == Parameter_kind::path) return "a path";
  const bool low = std::isfinite(p.min), high = std::isfinite(p.max);
  if (!low && !high) return p.kind == Parameter_kind::integer ? "any integer" : "any real";
  if (!high) return std::string(p.min_open ? "> " : ">= ") + shortest_number(p.min);
  if (!low) return std::string(p.max_open ? "< " : "<= ") + shortest_number(p.max);
  return std::string(p.min_open ? "(" : "[") + shortest_number(p.min) + ", " + shortest_number(p.max) +
         (p.max_open ? ")" : "]");
}

//! The value as text (numbers in their shortest form that reads back the same).
inline std::string value_text(const Parameter_value& v) {
  switch (v.kind) {
    case Parameter_kind::real: return internal::shortest_number(v.real);
    case Parameter_kind::integer: return std::to_string(v.integer);
    default: return v.text;
  }
}

//! Parses `text` as a value of `p`; throws `Invalid_parameter` naming the key when it does
//! not parse or lies outside the range (the whole text must parse: an embedded NUL is not
//! its end).
inline Parameter_value parse_parameter(const Parameter_info& p, const std::string& text) {
  auto bad = [&](const std::string& why) {
    throw Invalid_parameter("bad value '" + internal::printable(text) + "' for parameter '" + p.key + "': " + why);
  };
  auto inside = [&](double x) {
    return (p.min_open ? x > p.min : x >= p.min) && (p.max_open ? x < p.max : x <= p.max);
  };
  Parameter_value v;
  v.kind = p.kind;
  switch (p.kind) {
    case Parameter_kind::real: {
      char* end = nullptr;
      errno = 0;
      v.real = std::strtod(text.c_str(), &end);
      // Overflow is refused; underflow (ERANGE with a subnormal or zero result) is the
      // number it reads as, checked against the range like any other.
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v.real) ||
          (errno == ERANGE && std::abs(v.real) >= std::numeric_limits<double>::min()))
        bad("not a finite number");
      if (!inside(v.real)) bad("outside " + range_text(p) + " (" + p.unit + ")");
      break;
    }
    case Parameter_kind::integer: {
      char* end = nullptr;
      errno = 0;
      v.integer = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) bad("not an integer");
      if (!inside(static_cast<double>(v.integer))) bad("outside " + range_text(p));
      break;
    }
    case Parameter_kind::choice:
      if (std::find(p.choices.begin(), p.choices.end(), text) == p.choices.end())
        bad("expected one of " + range_text(p) + " (" + p.help + ")");
      v.text = text;
      break;
    case Parameter_kind::path:
      if (text.empty()) bad("empty path");
      if (text.find('\0') != std::string::npos) bad("a NUL character in the path");
      v.text = text;
      break;
  }
  return v;
}

//! A key bound to a member (or a member of a member) of `Options`.
template <class Options>
class Parameter_binding {
public:
  //! A number member (floating point: real; integral: integer).
  template <class T, typename = std::enable_if_t<std::is_arithmetic<T>::value>>
  Parameter_binding(Parameter_info info, T Options::*member)
      : Parameter_binding(std::move(info), [member](Options& o) -> T& { return o.*member; }) {}
  //! A number member of a member.
  template <class M, class T, typename = std::enable_if_t<std::is_arithmetic<T>::value>>
  Parameter_binding(Parameter_info info, M Options::*outer, T M::*member)
      : Parameter_binding(std::move(info), [outer, member](Options& o) -> T& { return (o.*outer).*member; }) {}
  //! An enum (or bool) member, one name per value.
  template <class E, typename = std::enable_if_t<std::is_enum<E>::value || std::is_same<E, bool>::value>>
  Parameter_binding(Parameter_info info, E Options::*member, std::vector<std::pair<std::string, E>> names)
      : info_(std::move(info)) {
    info_.kind = Parameter_kind::choice;
    info_.choices.clear();
    for (const auto& n : names) info_.choices.push_back(n.first);
    assign_ = [member, names](Options& o, const Parameter_value& v) {
      for (const auto& n : names)
        if (n.first == v.text) o.*member = n.second;
    };
    read_ = [member, names](const Options& o) {
      Parameter_value v;
      v.kind = Parameter_kind::choice;
      for (const auto& n : names)
        if (n.second == o.*member) v.text = n.first;
      return v;
    };
  }
  //! A path (text) member.
  Parameter_binding(Parameter_info info, std::string Options::*member) : info_(std::move(info)) {
    info_.kind = Parameter_kind::path;
    assign_ = [member](Options& o, const Parameter_value& v) { o.*member = v.text; };
    read_ = [member](const Options& o) {
      Parameter_value v;
      v.kind = Parameter_kind::path;
      v.text = o.*member;
      return v;
    };
  }

  const Parameter_info& info() const { return info_; }
  const std::string& key() const { return info_.key; }
  //! Stores a value parsed by `parse_parameter(info(), ...)`.
  void assign(Options& o, const Parameter_value& v) const { assign_(o, v); }
  //! The member's value.
  Parameter_value value(const Options& o) const { return read_(o); }

private:
  template <class Access>
  Parameter_binding(Parameter_info info, Access access) : info_(std::move(info)) {
    using T = std::remove_reference_t<decltype(access(std::declval<Options&>()))>;
    if (std::is_floating_point<T>::value) {
      info_.kind = Parameter_kind::real;
    } else {
      info_.kind = Parameter_kind::integer;
      // The range must fit the member: no value the table admits may wrap around.
      info_.min = std::max(info_.min, static_cast<double>(std::numeric_limits<T>::min()));
      info_.max = std::min(info_.max, static_cast<double>(std::numeric_limits<T>::max()));
    }
    assign_ = [access](Options& o, const Parameter_value& v) {
      if (v.kind == Parameter_kind::real) access(o) = static_cast<T>(v.real);
      else access(o) = static_cast<T>(v.integer);
    };
    read_ = [access](const Options& o) {
      Parameter_value v;
      const T x = access(const_cast<Options&>(o));
      if (std::is_floating_point<T>::value) v.kind = Parameter_kind::real, v.real = static_cast<double>(x);
      else v.kind = Parameter_kind::integer, v.integer = static_cast<long long>(x);
      return v;
    };
  }

  Parameter_info info_;
  std::function<void(Options&, const Parameter_value&)> assign_;
  std::function<Parameter_value(const Options&)> read_;
};

template <class Options>
using Parameter_bindings = std::vector<Parameter_binding<Options>>;

//! The key of `bindings` named `key`, or null.
template <class Options>
const Parameter_binding<Options>* find_binding(const Parameter_bindings<Options>& bindings, const std::string& key) {
  for (const Parameter_binding<Options>& b : bindings)
    if (b.key() == key) return &b;
  return nullptr;
}

//! The parameter members of a `PipelineStage` (doc/concepts/PipelineStage.md) whose options
//! `Derived::options` (of type `Options`) are bound by `Derived::bindings()`.
template <class Derived, class Options>
struct Bound_parameters {
  using Bindings = Parameter_bindings<Options>;
  static std::vector<std::string> keys() {
    std::vector<std::string> k;
    for (const auto& b : Derived::bindings()) k.push_back(b.key());
    return k;
  }
  const Parameter_info* parameter(const std::string& key) const {
    const auto* b = find_binding(Derived::bindings(), key);
    return b ? &b->info() : nullptr;
  }
  void set(const std::string& key, const Parameter_value& v) {
    find(key).assign(static_cast<Derived&>(*this).options, v);
  }
  Parameter_value get(const std::string& key) const { return find(key).value(static_cast<const Derived&>(*this).options); }

private:
  static const Parameter_binding<Options>& find(const std::string& key) {
    const auto* b = find_binding(Derived::bindings(), key);
    if (!b) throw Invalid_parameter(std::string("stage '") + Derived::name + "' has no parameter '" + key + "'");
    return *b;
  }
};

//! The parameter members of a stage without run-time keys.
struct No_parameters {
  static std::vector<std::string> keys() { return {}; }
  const Parameter_info* parameter(const std::string&) const { return nullptr; }
  void set(const std::string& key, const Parameter_value&) {
    throw Invalid_parameter("this stage has no parameter '" + key + "'");
  }
  Parameter_value get(const std::string& key) const {
    throw Invalid_parameter("this stage has no parameter '" + key + "'");
  }
};

} // namespace quadpart

#endif
