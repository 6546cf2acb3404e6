#pragma once
// Test helpers for scene files: a TOML scene as ordered sections of `key = value` lines, so
// that each bad case is a one-line change of a valid scene, and a temporary directory.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>
#include <utility>
#include <vector>

namespace granrad::testing {

// Sections in order ("" is the top level; a section named "[particles]" is written as the
// array-of-tables header [[particles]]).
class SceneText {
 public:
  // Set (replace or add) `key = value` in a section; adds the section if missing.
  SceneText& set(const std::string& section, const std::string& key, const std::string& value) {
    auto& lines = find_or_add(section);
    for (auto& kv : lines)
      if (kv.first == key) {
        kv.second = value;
        return *this;
      }
    lines.emplace_back(key, value);
    return *this;
  }
  SceneText& erase(const std::string& section, const std::string& key) {
    for (auto& s : sections_)
      if (s.first == section)
        for (auto it = s.second.begin(); it != s.second.end(); ++it)
          if (it->first == key) {
            s.second.erase(it);
            return *this;
          }
    FAIL("test helper: no key " << section << "." << key);
    return *this;
  }
  SceneText& erase(const std::string& section) {
    for (auto it = sections_.begin(); it != sections_.end(); ++it)
      if (it->first == section) {
        sections_.erase(it);
        return *this;
      }
    FAIL("test helper: no section " << section);
    return *this;
  }
  // Raw TOML appended at the end (a syntax error, [[medium.region]] tables, a second set).
  SceneText& append(const std::string& raw) {
    tail_ += raw;
    return *this;
  }

  std::string str() const {
    std::ostringstream o;
    for (const auto& [name, lines] : sections_) {
      if (!name.empty()) o << "\n[" << name << "]\n";
      for (const auto& [k, v] : lines) o << k << " = " << v << "\n";
    }
    o << tail_;
    return o.str();
  }

 private:
  std::vector<std::pair<std::string, std::string>>& find_or_add(const std::string& section) {
    for (auto& s : sections_)
      if (s.first == section) return s.second;
    sections_.emplace_back(section, std::vector<std::pair<std::string, std::string>>{});
    return sections_.back().second;
  }
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> sections_;
  std::string tail_;
};

// A fresh, empty directory under the system's temporary directory, removed at the end.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "granrad_test") {
    static std::atomic<int> counter{0};
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

}  // namespace granrad::testing
