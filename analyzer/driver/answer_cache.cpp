#include "driver/answer_cache.h"

#include "core/hash.h"

namespace tierlint {
namespace {

std::string EntryKey(const AnswerKey& key, const std::string& rendering) {
  return HashHex("rendered answer\n" + key.slot + "\n" + rendering);
}

}  // namespace

// An entry: the length of the metadata, a newline, the metadata (MessagePack:
// the inputs' digest, diagnostics, exit status, included files), then the
// output's bytes as they are, so that a report of megabytes is read, not
// decoded.
std::optional<Answer> AnswerCache::Load(const AnswerKey& key, const std::string& rendering) const {
  std::optional<std::string> entry = cache_.LoadBytes(EntryKey(key, rendering));
  if (!entry) return std::nullopt;
  try {
    const size_t newline = entry->find('\n');
    if (newline > 20) return std::nullopt;  // npos too: a length has a few digits
    const size_t meta_size = std::stoull(entry->substr(0, newline));
    if (meta_size > entry->size() - newline - 1) return std::nullopt;
    const Json meta = Json::from_msgpack(entry->substr(newline + 1, meta_size));
    if (meta.at("digest").get<std::string>() != key.digest) return std::nullopt;
    Answer answer;
    answer.diagnostics = meta.at("diagnostics").get<std::string>();
    answer.exit_status = meta.at("exit_status").get<int>();
    for (const Json& include : meta.at("included"))
      answer.included.emplace_back(include.at(0).get<std::string>(),
                                   include.at(1).get<std::string>());
    if (!IncludesUnchanged(answer.included)) return std::nullopt;
    entry->erase(0, newline + 1 + meta_size);
    answer.output = std::move(*entry);
    return answer;
  } catch (const std::exception&) {
    return std::nullopt;  // a malformed entry is recomputed
  }
}

void AnswerCache::Store(const AnswerKey& key, const std::string& rendering,
                        const Answer& answer) const {
  Json included = Json::array();
  for (const auto& [path, hash] : answer.included) included.push_back({path, hash});
  const Json meta = {{"digest", key.digest},
                     {"diagnostics", answer.diagnostics},
                     {"exit_status", answer.exit_status},
                     {"included", included}};
  std::string bytes;
  Json::to_msgpack(meta, bytes);
  cache_.StoreBytes(EntryKey(key, rendering),
                    std::to_string(bytes.size()) + "\n" + bytes + answer.output);
}

}  // namespace tierlint
