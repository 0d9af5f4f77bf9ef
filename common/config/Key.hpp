#pragma once
// One declaration per tunable. A component's Config struct declares each key where it declares the field,
// in the field's default member initializer:
//
//   struct FusionConfig {
//     double window_s = config::key(&window_s, "window_s", 0.1, {1e-3, 1.0},
//                                   "A thermal frame paints the points measured within +-window_s/2, s");
//     VoxelMapConfig map = config::group(&map, "map");
//   };
//
// The field stays a plain `double` with its default; the struct stays a plain, copyable aggregate. From
// that one statement every reader of configuration derives: ConfigSchema::add_group() binds the keys to an
// object (YAML files, `set KEY=VALUE`, command-line overrides, --print-default-config, the README key
// tables, the canonical text of the config hash), and config::validate_keys() checks a Config built in
// code. A Config's validate() keeps only the rules that involve several keys.
//
// How: key() returns the default. When keys_of<T>() runs (once per type) it default-constructs a T while a
// thread-local recorder is active, and each key() (and group(), which prefixes the keys of a nested Config)
// records its name, check, help and the field's offset in the object (group() adds the nested Config's own
// keys at the member's offset). Outside that, key() is a load of a thread-local pointer and a return.
#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/config/Check.hpp"

namespace thermolio::config {

class ConfigError;

// A key's flags: `runtime` keys may be changed while the program runs (set-param); a `required` key (or
// group) must be given whenever the mapping it belongs in is (its default is never used, so its check does
// not apply to the default).
enum class KeyFlags : unsigned { none = 0, runtime = 1, required = 2 };
inline constexpr KeyFlags runtime = KeyFlags::runtime;
inline constexpr KeyFlags required = KeyFlags::required;
constexpr KeyFlags operator|(KeyFlags a, KeyFlags b) {
  return static_cast<KeyFlags>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool has(KeyFlags flags, KeyFlags flag) {
  return (static_cast<unsigned>(flags) & static_cast<unsigned>(flag)) != 0;
}

// One key of a Config type, as recorded: where its field is in the object and what it allows. The typed
// parts (parse, check, format) live behind `kind`.
struct KeyKind;
struct KeyDecl {
  std::string name;  // dotted path within the Config ("map.voxel_size_m")
  std::string help;
  bool runtime = false;
  std::size_t offset = 0;  // of the field from the start of the Config object
  std::shared_ptr<const KeyKind> kind;
  // Bit i set: the i-th part of the dotted name (0 = the outermost group) must be present when the mapping
  // holding it is.
  unsigned required_parts = 0;
};

// The typed half of a key, type-erased: reads a value from text (a scalar or a list's items), checks it,
// writes it into the field, and formats the field. Every failure is a message without the key's name (the
// caller adds source and key).
struct KeyKind {
  virtual ~KeyKind() = default;
  virtual std::string type() const = 0;     // "number", "integer", "list of strings", ...
  virtual std::string allowed() const = 0;  // "1 .. 64", "one of: a, b", ""
  virtual bool is_list() const = 0;
  virtual std::string item_type() const = 0;  // a list's items' type ("string"); "" for a scalar
  virtual std::string format(const void* field) const = 0;  // YAML text of the value
  // "" and the field written when the value is valid; else why not, the field untouched.
  virtual std::string assign_scalar(void* field, const std::string& text) const = 0;
  // An item that is not a value of the item type sets *bad_item to its index.
  virtual std::string assign_list(void* field, const std::vector<std::string>& items,
                                  std::size_t* bad_item) const = 0;
  // "" when the field's current value passes the check, else why not.
  virtual std::string refusal(const void* field) const = 0;
  // A list of lists ([[5, 26.0], [9, 28.5]]), for kinds of their own (config::custom_key); a bad row sets
  // *bad_row to its index.
  virtual bool takes_rows() const { return false; }
  virtual std::string assign_rows(void* field, const std::vector<std::vector<std::string>>& rows,
                                  std::size_t* bad_row) const {
    (void)field;
    (void)rows;
    (void)bad_row;
    return "";
  }

  // A list of groups (config::group_list): each item is a mapping read through item_keys(). resize() makes
  // the field hold `count` default items and returns the first; item_size() is the distance between items.
  // keyed_by(): the items are a mapping from name to item, the name going to this key of the item.
  virtual const std::vector<KeyDecl>* item_keys() const { return nullptr; }
  virtual void* resize(void* field, std::size_t count) const {
    (void)field;
    (void)count;
    return nullptr;
  }
  virtual std::size_t item_size() const { return 0; }
  virtual const std::string& keyed_by() const {
    static const std::string none;
    return none;
  }
};

namespace detail {

// Records the keys of one object while it is default-constructed (keys_of<T>()).
struct KeyRecorder {
  const unsigned char* base = nullptr;
  std::size_t size = 0;
  std::string prefix;  // "" or "map." while a nested group is constructed
  std::vector<KeyDecl> keys;
};
inline thread_local KeyRecorder* active_recorder = nullptr;

template <class T>
struct is_enum_vector : std::false_type {};
template <class U>
struct is_enum_vector<std::vector<U>> : std::is_enum<U> {};

// The item type of a list (void for a scalar).
template <class L>
struct item_of {
  using type = void;
};
template <class U>
struct item_of<std::vector<U>> {
  using type = U;
};
template <class L>
requires fixed_list<L>::value struct item_of<L> {
  using type = typename fixed_list<L>::item;
};

// The dotted name's number of parts less one ("a.b" -> 1).
inline unsigned depth_of(const std::string& name) {
  unsigned n = 0;
  for (char c : name) n += c == '.';
  return n;
}

template <class T>
class TypedKind final : public KeyKind {
 public:
  explicit TypedKind(Check<T> check) : check_(std::move(check)) {}
  std::string type() const override { return type_name<T>(); }
  std::string allowed() const override { return check_.allowed(); }
  bool is_list() const override { return is_list_v<T>; }
  std::string item_type() const override {
    if constexpr (is_list_v<T>) {
      return type_name<Item>();
    } else {
      return "";
    }
  }
  std::string format(const void* field) const override {
    const T& v = *static_cast<const T*>(field);
    if constexpr (std::is_enum_v<T>) {
      return check_.name_of(v);
    } else if constexpr (is_enum_vector<T>::value) {
      std::string s = "[";
      for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + check_.item().name_of(v[i]);
      return s + "]";
    } else {
      return format_value(v);
    }
  }
  std::string assign_scalar(void* field, const std::string& text) const override {
    if constexpr (is_list_v<T>) {
      return "expected a " + type() + (fixed_list<T>::value ? "" : ", e.g. [a, b]");
    } else if constexpr (is_optional<T>::value) {
      auto value = parse_scalar<typename T::value_type>(text);
      if (!value) return "value '" + text + "' is not a" + article() + " " + type() + allowed_suffix();
      return store(field, T(std::move(*value)));
    } else {
      auto value = parse(check_, text);
      if (!value) {
        if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
          // An integer the field's type cannot hold is out of range, not "not an integer".
          const size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
          if (text.size() > sign && text.find_first_not_of("0123456789", sign) == std::string::npos) {
            const std::string a = allowed();
            return "value " + text + " is out of range; allowed " +
                   (a.empty() ? format_value(std::numeric_limits<T>::min()) + " .. " +
                                    format_value(std::numeric_limits<T>::max())
                              : a);
          }
        }
        return "value '" + text + "' is not a" + article() + " " + type() + allowed_suffix();
      }
      return store(field, std::move(*value));
    }
  }
  std::string assign_list(void* field, const std::vector<std::string>& items,
                          std::size_t* bad_item) const override {
    if constexpr (is_list_v<T>) {
      T values{};
      if constexpr (fixed_list<T>::value) {
        const std::size_t min = check_.min_items();
        if (items.size() < min || items.size() > fixed_list<T>::size) {
          return "expected a " +
                 (min == fixed_list<T>::size ? type()
                                             : "list of " + std::to_string(min) + " .. " + type().substr(8)) +
                 ", got " + std::to_string(items.size());
        }
        values = *static_cast<const T*>(field);
      }
      for (std::size_t i = 0; i < items.size(); ++i) {
        auto value = parse(check_.item(), items[i]);
        if (!value) {
          *bad_item = i;
          return "item '" + items[i] + "' is not a" + article_of(type_name<Item>()) + " " + type_name<Item>();
        }
        if constexpr (fixed_list<T>::value) {
          values[i] = std::move(*value);
        } else {
          values.push_back(std::move(*value));
        }
      }
      return store(field, std::move(values));
    } else {
      (void)field;
      (void)items;
      (void)bad_item;
      return "expected a " + type() + allowed_paren() + ", got a list";
    }
  }
  std::string refusal(const void* field) const override {
    return check_.refusal(*static_cast<const T*>(field));
  }

 private:
  using Item = typename item_of<T>::type;
  Check<T> check_;

  template <class U>
  static std::optional<U> parse(const Check<U>& check, const std::string& text) {
    if constexpr (std::is_enum_v<U>) {
      return check.value_named(text);
    } else {
      return parse_scalar<U>(text);
    }
  }
  std::string store(void* field, T value) const {
    std::string why = check_.refusal(value);
    if (why.empty()) *static_cast<T*>(field) = std::move(value);
    return why;
  }
  static std::string article_of(const std::string& word) {
    return word.find_first_of("aeiou") == 0 ? "n" : "";
  }
  std::string article() const { return article_of(type()); }
  std::string allowed_suffix() const {
    const std::string a = allowed();
    return a.empty() ? "" : "; allowed " + a;
  }
  std::string allowed_paren() const {
    const std::string a = allowed();
    return a.empty() ? "" : " (" + a + ")";
  }
};

template <class T>
std::vector<KeyDecl> record_keys() {
  KeyRecorder recorder;
  alignas(T) unsigned char storage[sizeof(T)];
  recorder.base = storage;
  recorder.size = sizeof(T);
  KeyRecorder* const outer = active_recorder;
  active_recorder = &recorder;
  try {
    T* object = ::new (static_cast<void*>(storage)) T();
    object->~T();
  } catch (...) {
    active_recorder = outer;
    throw;
  }
  active_recorder = outer;
  // A Config built inside T's initializers other than through group() (a function returning one) would
  // record its keys here without a prefix: such mistakes show as a name or a field recorded twice.
  for (size_t i = 0; i < recorder.keys.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (recorder.keys[i].name == recorder.keys[j].name ||
          recorder.keys[i].offset == recorder.keys[j].offset) {
        throw std::logic_error("configuration key '" + recorder.keys[i].name +
                               "' is declared twice in one Config" + " (same name or field as '" +
                               recorder.keys[j].name +
                               "': a nested Config not declared with config::group?)");
      }
    }
  }
  return std::move(recorder.keys);
}

}  // namespace detail

// Declares the key `name` for `field` (a member of the Config being declared) and returns its default.
// Use it as the field's default member initializer; see the top of this file.
// A key of a value type of its own, read, checked and written by `kind` (a DiurnalCurve given as a number or
// as [hour, value] rows); otherwise as key() below.
template <class T>
T custom_key(T* field, const char* name, T default_value, std::shared_ptr<const KeyKind> kind,
             const char* help, KeyFlags flags = KeyFlags::none) {
  detail::KeyRecorder* const r = detail::active_recorder;
  if (r != nullptr) {
    const auto* at = reinterpret_cast<const unsigned char*>(field);
    if (at >= r->base && at + sizeof(T) <= r->base + r->size) {
      const std::string why = has(flags, required) ? std::string() : kind->refusal(&default_value);
      if (!why.empty())
        throw std::logic_error("configuration key '" + r->prefix + name + "': the default " + why);
      r->keys.push_back(KeyDecl{r->prefix + name, help, has(flags, runtime),
                                static_cast<std::size_t>(at - r->base), std::move(kind),
                                has(flags, required) ? 1u << detail::depth_of(r->prefix + name) : 0u});
    }
  }
  return default_value;
}

template <class T>
T key(T* field, const char* name, std::type_identity_t<T> default_value, Check<std::type_identity_t<T>> check,
      const char* help, KeyFlags flags = KeyFlags::none) {
  if (detail::active_recorder == nullptr) return default_value;
  return custom_key(field, name, std::move(default_value),
                    std::make_shared<detail::TypedKind<T>>(std::move(check)), help, flags);
}

// A key whose allowed values are all of its type's (booleans, free strings).
template <class T>
T key(T* field, const char* name, std::type_identity_t<T> default_value, const char* help,
      KeyFlags flags = KeyFlags::none) {
  return key(field, name, std::move(default_value), Check<T>{}, help, flags);
}

// The keys of Config type T, in declaration order (recorded once).
template <class T>
const std::vector<KeyDecl>& keys_of();

// A nested Config whose keys come under `name.`:
//   VoxelMapConfig map = config::group(&map, "map");
// Its keys are G's own (keys_of<G>()), at the member's offset. An empty name puts them beside the
// enclosing Config's own keys (a driver's keys next to the daemon's choice of driver). A group that is
// not `required` may be left out of a file (its keys keep their defaults, required ones included).
template <class G>
G group(G* member, const char* name, KeyFlags flags = KeyFlags::none) {
  detail::KeyRecorder* const r = detail::active_recorder;
  if (r != nullptr) {
    const auto* at = reinterpret_cast<const unsigned char*>(member);
    if (at >= r->base && at + sizeof(G) <= r->base + r->size) {
      const std::string prefix = *name == '\0' ? r->prefix : r->prefix + name + ".";
      const unsigned shift = detail::depth_of(prefix);
      // A required group "a.b" needs both of its parts.
      const unsigned own = has(flags, required) ? (1u << shift) - 1 : 0u;
      for (const KeyDecl& k : keys_of<G>()) {
        r->keys.push_back(KeyDecl{prefix + k.name, k.help, k.runtime,
                                  static_cast<std::size_t>(at - r->base) + k.offset, k.kind,
                                  (k.required_parts << shift) | own});
      }
    }
  }
  // G's own keys are not recorded again while its default is built (wherever the ABI builds it).
  struct Pause {
    detail::KeyRecorder* saved = detail::active_recorder;
    Pause() { detail::active_recorder = nullptr; }
    ~Pause() { detail::active_recorder = saved; }
  } pause;
  return G{};
}

template <class T>
const std::vector<KeyDecl>& keys_of() {
  static const std::vector<KeyDecl> keys = detail::record_keys<T>();
  return keys;
}

namespace detail {

template <class G>
class GroupListKind final : public KeyKind {
 public:
  explicit GroupListKind(std::string keyed_by) : keyed_by_(std::move(keyed_by)) {}
  std::string type() const override { return keyed_by_.empty() ? "list of mappings" : "mapping of names"; }
  std::string allowed() const override { return ""; }
  bool is_list() const override { return true; }
  std::string item_type() const override { return "mapping"; }
  std::string format(const void* field) const override {
    const auto& items = *static_cast<const std::vector<G>*>(field);
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i) {
      s += i ? ", {" : "{";
      const auto* item = reinterpret_cast<const unsigned char*>(&items[i]);
      for (std::size_t j = 0; j < keys_of<G>().size(); ++j) {
        const KeyDecl& k = keys_of<G>()[j];
        s += (j ? ", " : "") + k.name + ": " + k.kind->format(item + k.offset);
      }
      s += "}";
    }
    return s + "]";
  }
  std::string assign_scalar(void*, const std::string&) const override { return "expected a " + type(); }
  std::string assign_list(void*, const std::vector<std::string>&, std::size_t*) const override {
    return "expected a " + type();
  }
  std::string refusal(const void* field) const override {
    const auto& items = *static_cast<const std::vector<G>*>(field);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto* item = reinterpret_cast<const unsigned char*>(&items[i]);
      for (const KeyDecl& k : keys_of<G>()) {
        if (std::string why = k.kind->refusal(item + k.offset); !why.empty())
          return "item " + std::to_string(i) + ": " + k.name + ": " + why;
      }
    }
    return "";
  }
  const std::vector<KeyDecl>* item_keys() const override { return &keys_of<G>(); }
  void* resize(void* field, std::size_t count) const override {
    auto& items = *static_cast<std::vector<G>*>(field);
    items.assign(count, G{});
    return items.data();
  }
  std::size_t item_size() const override { return sizeof(G); }
  const std::string& keyed_by() const override { return keyed_by_; }

 private:
  std::string keyed_by_;
};

}  // namespace detail

// A list of nested Configs: in the file a list of mappings, item i's keys named "name[i].key":
//   std::vector<SurfaceSpec> surfaces = config::group_list(&surfaces, "surfaces", config::required);
// With `keyed_by`, the file holds a mapping from names to items instead ("materials.stone.emissivity"), each
// name going to the item's key `keyed_by` (which the item's mapping then may not give itself).
template <class G>
std::vector<G> group_list(std::vector<G>* member, const char* name, KeyFlags flags = KeyFlags::none,
                          const char* keyed_by = "") {
  detail::KeyRecorder* const r = detail::active_recorder;
  if (r != nullptr) {
    const auto* at = reinterpret_cast<const unsigned char*>(member);
    if (at >= r->base && at + sizeof(*member) <= r->base + r->size) {
      r->keys.push_back(KeyDecl{r->prefix + name, "", false, static_cast<std::size_t>(at - r->base),
                                std::make_shared<detail::GroupListKind<G>>(keyed_by),
                                has(flags, required) ? 1u << detail::depth_of(r->prefix + name) : 0u});
    }
  }
  return {};
}

// A member of a Config whose type declares keys of its own but which is not among this Config's keys: wiring
// the code sets (the rig's camera inside a pipeline's Config, which the rig file reads, not the daemon's):
//   camera::CameraIntrinsics intrinsics = config::unbound<camera::CameraIntrinsics>();
// Constructed with the recorder paused, so keys_of() of the enclosing Config does not take its keys.
template <class T>
T unbound() {
  struct Pause {
    detail::KeyRecorder* outer = std::exchange(detail::active_recorder, nullptr);
    ~Pause() { detail::active_recorder = outer; }
  } pause;
  return T{};
}

// Checks every key of a Config built in code against its declaration; throws KeyRefused(where.key, why) for
// the first value its key does not allow. `where` is the group the Config stands under ("lio", "lio.map") or
// "" at the top. A component's validate() calls it, then checks its rules across keys.
template <class T>
void validate_keys(const T& config, const std::string& where);

}  // namespace thermolio::config

#include "common/config/ConfigError.hpp"

namespace thermolio::config {

// Throws KeyRefused(where.key, "value V RULE") for a rule across keys: refuse("lio.scan", "max_range_m",
// 0.2, "must be larger than min_range_m").
template <class T>
[[noreturn]] void refuse(const std::string& where, const std::string& key, const T& value,
                         const std::string& rule) {
  throw KeyRefused(where.empty() ? key : where + "." + key, "value " + format_plain(value) + " " + rule);
}

template <class T>
void validate_keys(const T& config, const std::string& where) {
  const auto* base = reinterpret_cast<const unsigned char*>(&config);
  for (const KeyDecl& k : keys_of<T>()) {
    if (std::string why = k.kind->refusal(base + k.offset); !why.empty()) {
      throw KeyRefused(where.empty() ? k.name : where + "." + k.name, why);
    }
  }
}

}  // namespace thermolio::config
