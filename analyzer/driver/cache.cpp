#include "driver/cache.h"

#include <elf.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/file_io.h"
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

bool IncludesUnchanged(const std::vector<std::pair<std::string, std::string>>& included) {
  return std::all_of(included.begin(), included.end(), [](const auto& include) {
    const std::optional<std::string> now = ReadFile(include.first);
    return now && HashHex(*now) == include.second;
  });
}

std::string ResultCache::PathFor(const std::string& key) const {
  return (fs::path(dir_) / key.substr(0, 2) / (key + ".msgpack")).string();
}

std::optional<Json> ResultCache::Load(const std::string& key) const {
  const std::optional<std::string> payload = LoadBytes(key);
  if (!payload) return std::nullopt;
  try {
    return Json::from_msgpack(*payload);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void ResultCache::Store(const std::string& key, const Json& payload) const {
  if (!enabled() || key.size() < 2) return;
  std::string bytes;
  Json::to_msgpack(payload, bytes);
  StoreBytes(key, bytes);
}

std::optional<std::string> ResultCache::LoadBytes(const std::string& key) const {
  if (!enabled() || key.size() < 2) return std::nullopt;
  std::optional<std::string> entry = ReadFile(PathFor(key));
  if (!entry || entry->empty()) return std::nullopt;
  // A header line (the magic and the payload's hash), then the payload.
  const size_t header_end = std::min(entry->find('\n'), entry->size());
  const std::string header = entry->substr(0, header_end);
  if (header.rfind(kMagic, 0) != 0) return std::nullopt;
  entry->erase(0, std::min(header_end + 1, entry->size()));  // in place: no copy of megabytes
  if (header.substr(std::string(kMagic).size()) != HashHex(*entry)) return std::nullopt;
  return entry;
}

void ResultCache::StoreBytes(const std::string& key, const std::string& payload) const {
  if (!enabled() || key.size() < 2) return;
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  const fs::path path = PathFor(key);
  fs::create_directories(path.parent_path(), ec);
  if (ec) return;  // a cache that cannot be written is only slower
  std::ostringstream temp_name;
  temp_name << path.string() << ".tmp." << getpid() << "."
            << std::hash<std::thread::id>{}(std::this_thread::get_id()) << "." << counter++;
  {
    std::ofstream out(temp_name.str(), std::ios::binary);
    out << kMagic << HashHex(payload) << "\n" << payload;
    if (!out) {
      fs::remove(temp_name.str(), ec);
      return;
    }
  }
  fs::rename(temp_name.str(), path, ec);
  if (ec) fs::remove(temp_name.str(), ec);
}

// Read from the executable's own ELF notes: __DATE__/__TIME__ of this file
// would stay the same when only another source file changed.
std::string ExecutableBuildId() {
  static const std::string identity = [] {
    std::string id;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
          auto* result = static_cast<std::string*>(out);
          for (int i = 0; i < info->dlpi_phnum; ++i) {
            const ElfW(Phdr)& phdr = info->dlpi_phdr[i];
            if (phdr.p_type != PT_NOTE) continue;
            // The notes are at the object's load address plus their offset.
            const char* at = reinterpret_cast<const char*>(  // NOLINT(performance-no-int-to-ptr)
                info->dlpi_addr + phdr.p_vaddr);
            const char* end = at + phdr.p_memsz;
            while (at + sizeof(ElfW(Nhdr)) <= end) {
              const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(at);
              const char* name = at + sizeof(ElfW(Nhdr));
              const char* desc = name + ((note->n_namesz + 3) & ~3u);
              if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 &&
                  std::memcmp(name, "GNU", 4) == 0 && desc + note->n_descsz <= end)
                *result = HashHex(std::string(desc, note->n_descsz));
              at = desc + ((note->n_descsz + 3) & ~3u);
            }
          }
          return 1;  // the first object is the executable itself
        },
        &id);
    return id.empty() ? std::string(__DATE__ " " __TIME__) : id;
  }();
  return identity;
}

}  // namespace tierlint
