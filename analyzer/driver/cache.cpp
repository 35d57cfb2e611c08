#include "driver/cache.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/hash.h"

namespace tierlint {
namespace fs = std::filesystem;
namespace {

// Version 2: the payload is MessagePack, not JSON text (parsed about 3x faster,
// which is most of a cached re-run).
constexpr const char* kMagic = "tierlint-cache 2 ";

}  // namespace

std::string ResultCache::DefaultDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return (fs::path(xdg) / "tierlint").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "tierlint").string();
  return {};
}

std::string ResultCache::PathFor(const std::string& key) const {
  return (fs::path(dir_) / key.substr(0, 2) / (key + ".msgpack")).string();
}

std::optional<Json> ResultCache::Load(const std::string& key) const {
  if (!enabled() || key.size() < 2) return std::nullopt;
  std::ifstream in(PathFor(key), std::ios::binary);
  if (!in) return std::nullopt;
  std::string header;
  if (!std::getline(in, header) || header.rfind(kMagic, 0) != 0) return std::nullopt;
  std::ostringstream body;
  body << in.rdbuf();
  const std::string payload = body.str();
  if (header.substr(std::string(kMagic).size()) != HashHex(payload)) return std::nullopt;
  try {
    return Json::from_msgpack(payload);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void ResultCache::Store(const std::string& key, const Json& payload) const {
  if (!enabled() || key.size() < 2) return;
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  const fs::path path = PathFor(key);
  fs::create_directories(path.parent_path(), ec);
  if (ec) return;  // a cache that cannot be written is only slower
  std::string text;
  Json::to_msgpack(payload, text);
  std::ostringstream temp_name;
  temp_name << path.string() << ".tmp." << getpid() << "."
            << std::hash<std::thread::id>{}(std::this_thread::get_id()) << "." << counter++;
  {
    std::ofstream out(temp_name.str(), std::ios::binary);
    out << kMagic << HashHex(text) << "\n" << text;
    if (!out) {
      fs::remove(temp_name.str(), ec);
      return;
    }
  }
  fs::rename(temp_name.str(), path, ec);
  if (ec) fs::remove(temp_name.str(), ec);
}

}  // namespace tierlint
