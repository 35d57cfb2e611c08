#include "lsp/lsp_server.h"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "core/json.h"
#include "lsp/document_analysis.h"
#include "lsp/document_text.h"
#include "lsp/features.h"

namespace tierlint {
namespace {

using Clock = std::chrono::steady_clock;

// JSON-RPC and LSP error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kServerNotInitialized = -32002;
constexpr int kRequestCancelled = -32800;

// LSP's MessageType.
constexpr int kMessageWarning = 2;

// `key` of `object` when it is an integer, else `fallback` (a client's odd
// message never leaves a document half-open).
int IntOr(const Json& object, const char* key, int fallback) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number_integer())
    return fallback;
  return object[key].get<int>();
}

Json InitializeResult() {
  return {{"capabilities",
           {{"positionEncoding", "utf-16"},
            // Full: every change sends the whole text, which the analysis
            // needs whole anyway.
            {"textDocumentSync", {{"openClose", true}, {"change", 1}}},
            {"hoverProvider", true},
            {"inlayHintProvider", true},
            {"codeLensProvider", {{"resolveProvider", false}}},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}}}},
          {"serverInfo", {{"name", "tierlint"}, {"version", TIERLINT_VERSION}}}};
}

class Server {
 public:
  Server(const LspServerOptions& options, DocumentAnalyzer* analyzer)
      : options_(options), analyzer_(analyzer) {}

  int Serve() {
    worker_ = std::thread([this] { AnalysisLoop(); });
    MessageReader reader(options_.input_fd, options_.limits);
    int status = 1;
    for (;;) {
      MessageReader::Outcome next = reader.Next();
      if (next.status == MessageReader::Status::kEndOfStream) {
        status = shutdown_requested_ ? 0 : 1;
        break;
      }
      if (next.status == MessageReader::Status::kFramingError) {
        SendError(nullptr, kParseError, "tierlint lsp: " + next.error);
        continue;
      }
      Json message = Json::parse(next.body, nullptr, /*allow_exceptions=*/false);
      if (message.is_discarded()) {
        SendError(nullptr, kParseError, "tierlint lsp: the message is not JSON");
        continue;
      }
      if (message.is_object() && message.value("method", Json()) == "exit") {
        status = shutdown_requested_ ? 0 : 1;
        break;
      }
      try {
        Dispatch(message);
      } catch (const std::exception& e) {
        // A field of the wrong type (nlohmann::json throws on it): the
        // message's error, not the server's end.
        const bool request = message.is_object() && message.contains("id") &&
                             (message["id"].is_string() || message["id"].is_number_integer());
        if (request)
          SendError(message["id"], kInvalidParams, std::string("tierlint lsp: ") + e.what());
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    worker_.join();
    return status;
  }

 private:
  struct Document {
    std::string path;
    int version = 0;
    // Counts the texts the document had: what "stale" is judged by (a client
    // may send two texts under one version number).
    uint64_t revision = 0;
    DocumentText text;
    std::shared_ptr<const DocumentAnalysis> analysis;
    uint64_t analysis_revision = 0;  // 0: none yet
    uint64_t analysis_settings = 0;
    bool wanted = false;  // an analysis of `version` is to run at `due`
    Clock::time_point due;
  };
  // A request that waits for its document's current analysis.
  struct Waiting {
    Json id;
    std::string method;
    Json params;
    std::string uri;
  };

  void Send(const Json& message) {
    std::lock_guard<std::mutex> lock(output_mutex_);
    WriteFramedMessage(options_.output_fd,
                       message.dump(-1, ' ', false, Json::error_handler_t::replace));
  }
  void SendResult(const Json& id, const Json& result) {
    Send({{"jsonrpc", "2.0"}, {"id", id}, {"result", result}});
  }
  void SendError(const Json& id, int code, const std::string& message) {
    Send({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
  }
  void Notify(const std::string& method, const Json& params) {
    Send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }
  void ShowProblems(const std::vector<std::string>& problems) {
    for (const std::string& p : problems)
      Notify("window/showMessage", {{"type", kMessageWarning}, {"message", p}});
  }

  void Dispatch(const Json& message) {
    const bool has_id = message.is_object() && message.contains("id");
    const Json id = has_id ? message["id"] : Json(nullptr);
    if (!message.is_object() || !message.contains("method") || !message["method"].is_string() ||
        (has_id && !id.is_string() && !id.is_number_integer())) {
      // A response from the client (to a request this server never sends)
      // has no method and is not an error.
      if (message.is_object() && has_id &&
          (message.contains("result") || message.contains("error")))
        return;
      SendError(has_id && (id.is_string() || id.is_number_integer()) ? id : Json(nullptr),
                kInvalidRequest, "tierlint lsp: not a JSON-RPC request or notification");
      return;
    }
    const std::string method = message["method"].get<std::string>();
    const Json params = message.value("params", Json::object());
    if (!has_id) {
      HandleNotification(method, params);
      return;
    }
    if (method == "initialize") {
      std::vector<std::string> problems;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        settings_ =
            SettingsFromJson(params.value("initializationOptions", Json()), settings_, &problems);
      }
      initialized_ = true;
      SendResult(id, InitializeResult());
      ShowProblems(problems);
      return;
    }
    if (!initialized_) {
      SendError(id, kServerNotInitialized, "tierlint lsp: initialize comes first");
      return;
    }
    if (shutdown_requested_) {
      SendError(id, kInvalidRequest, "tierlint lsp: the server is shutting down");
      return;
    }
    if (method == "shutdown") {
      shutdown_requested_ = true;
      SendResult(id, nullptr);
      return;
    }
    if (method == "textDocument/hover" || method == "textDocument/inlayHint" ||
        method == "textDocument/codeLens") {
      const std::string uri = params.value("textDocument", Json::object()).value("uri", "");
      std::unique_lock<std::mutex> lock(mutex_);
      auto doc = documents_.find(uri);
      if (doc == documents_.end()) {
        lock.unlock();
        SendError(id, kInvalidParams, "tierlint lsp: " + uri + " is not open");
        return;
      }
      if (!IsCurrent(doc->second)) {
        // Read the request's numbers now: a field of the wrong type is this
        // request's error (Dispatch answers it) before it waits, not an
        // exception on the analysis thread when its answer is due.
        RequestedLines(method, params);
        waiting_.push_back({id, method, params, uri});
        return;
      }
      const Json result = Answer(method, params, doc->second);
      lock.unlock();
      SendResult(id, result);
      return;
    }
    if (method == "textDocument/codeAction") {
      const std::string uri = params.value("textDocument", Json::object()).value("uri", "");
      std::unique_lock<std::mutex> lock(mutex_);
      auto doc = documents_.find(uri);
      const Json result =
          doc == documents_.end()
              ? Json::array()
              : CodeActions(doc->second.text, uri,
                            params.value("context", Json::object()).value("diagnostics", Json()));
      lock.unlock();
      SendResult(id, result);
      return;
    }
    SendError(id, kMethodNotFound, "tierlint lsp: no method " + method);
  }

  void HandleNotification(const std::string& method, const Json& params) {
    if (!initialized_) return;  // the protocol drops notifications before initialize
    if (method == "$/cancelRequest") {
      const Json id = params.value("id", Json());
      std::vector<Json> cancelled;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = waiting_.begin(); it != waiting_.end();) {
          if (it->id == id) {
            cancelled.push_back(it->id);
            it = waiting_.erase(it);
          } else {
            ++it;
          }
        }
      }
      for (const Json& c : cancelled) SendError(c, kRequestCancelled, "tierlint lsp: cancelled");
      return;
    }
    const Json& doc_params = params.value("textDocument", Json::object());
    const std::string uri = doc_params.is_object() ? doc_params.value("uri", "") : "";
    if (method == "textDocument/didOpen") {
      const std::string path = PathFromFileUri(uri);
      if (path.empty() || !doc_params.value("text", Json()).is_string()) return;
      std::lock_guard<std::mutex> lock(mutex_);
      Document& doc = documents_[uri];
      doc.path = path;
      doc.version = IntOr(doc_params, "version", 0);
      doc.text = DocumentText(doc_params["text"].get<std::string>());
      ++doc.revision;
      Schedule(&doc, std::chrono::milliseconds(0));
    } else if (method == "textDocument/didChange") {
      const Json changes = params.value("contentChanges", Json::array());
      if (!changes.is_array() || changes.empty() || !changes.back().is_object() ||
          !changes.back().value("text", Json()).is_string())
        return;
      std::lock_guard<std::mutex> lock(mutex_);
      auto doc = documents_.find(uri);
      if (doc == documents_.end()) return;
      doc->second.version = IntOr(doc_params, "version", doc->second.version + 1);
      // Full sync: the last change is the whole text.
      doc->second.text = DocumentText(changes.back()["text"].get<std::string>());
      ++doc->second.revision;
      Schedule(&doc->second, std::chrono::milliseconds(settings_.debounce_ms));
    } else if (method == "textDocument/didClose") {
      std::vector<Json> dropped;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        documents_.erase(uri);
        for (auto it = waiting_.begin(); it != waiting_.end();) {
          if (it->uri == uri) {
            dropped.push_back(it->id);
            it = waiting_.erase(it);
          } else {
            ++it;
          }
        }
      }
      for (const Json& id : dropped)
        SendError(id, kRequestCancelled, "tierlint lsp: the document was closed");
      Notify("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", Json::array()}});
    } else if (method == "workspace/didChangeConfiguration") {
      std::vector<std::string> problems;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        settings_ = SettingsFromJson(params.value("settings", Json()), settings_, &problems);
        ++settings_generation_;
        for (auto& [ignored, doc] : documents_) Schedule(&doc, std::chrono::milliseconds(0));
      }
      ShowProblems(problems);
    }
  }

  // Under mutex_.
  void Schedule(Document* doc, std::chrono::milliseconds delay) {
    doc->wanted = true;
    doc->due = Clock::now() + delay;
    wake_.notify_all();
  }
  bool IsCurrent(const Document& doc) const {
    return doc.analysis && doc.analysis_revision == doc.revision &&
           doc.analysis_settings == settings_generation_ && !doc.wanted;
  }
  // The lines a hover or inlay-hint request asks about (first, last); throws
  // nlohmann's type_error on a field of the wrong type.
  static std::pair<int, int> RequestedLines(const std::string& method, const Json& params) {
    if (method == "textDocument/hover") {
      const int line = params.value("position", Json::object()).value("line", 0);
      return {line, line};
    }
    if (method == "textDocument/inlayHint") {
      const Json range = params.value("range", Json::object());
      return {range.value("start", Json::object()).value("line", 0),
              range.value("end", Json::object()).value("line", 1 << 30)};
    }
    return {0, 0};
  }
  // Under mutex_, for a document whose analysis is current.
  Json Answer(const std::string& method, const Json& params, const Document& doc) const {
    const auto [first, last] = RequestedLines(method, params);
    if (method == "textDocument/hover") return LineCostHover(*doc.analysis, doc.text, first);
    if (method == "textDocument/inlayHint")
      return InlayHints(*doc.analysis, doc.text, settings_, first, last);
    return ShaderTotalsLenses(*doc.analysis, doc.text);
  }

  void AnalysisLoop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_) {
      // The document whose analysis is due first.
      Document* next = nullptr;
      std::string next_uri;
      for (auto& [uri, doc] : documents_)
        if (doc.wanted && (!next || doc.due < next->due)) {
          next = &doc;
          next_uri = uri;
        }
      if (!next) {
        wake_.wait(lock);
        continue;
      }
      if (next->due > Clock::now()) {
        wake_.wait_until(lock, next->due);
        continue;
      }
      next->wanted = false;
      const std::string path = next->path;
      const std::string text = next->text.text();
      const int version = next->version;
      const uint64_t revision = next->revision;
      const LspSettings settings = settings_;
      const uint64_t generation = settings_generation_;
      lock.unlock();
      std::shared_ptr<const DocumentAnalysis> analysis;
      try {
        analysis =
            std::make_shared<const DocumentAnalysis>(analyzer_->Analyze(path, text, settings));
      } catch (const std::exception& e) {
        // An internal error is this document's diagnostic; the server goes on.
        DocumentAnalysis failed;
        failed.path = path;
        failed.report = {{"inputs", Json::array()}};
        failed.problems.push_back(std::string("tierlint: internal error: ") + e.what());
        analysis = std::make_shared<const DocumentAnalysis>(std::move(failed));
      }
      lock.lock();
      auto doc = documents_.find(next_uri);
      // Closed, edited or reconfigured meanwhile: a newer analysis is wanted
      // (or none); this one is stale and never shown.
      if (doc == documents_.end() || doc->second.revision != revision ||
          generation != settings_generation_)
        continue;
      doc->second.analysis = analysis;
      doc->second.analysis_revision = revision;
      doc->second.analysis_settings = generation;
      std::vector<Json> out;
      out.push_back(
          {{"jsonrpc", "2.0"},
           {"method", "textDocument/publishDiagnostics"},
           {"params", PublishDiagnosticsParams(*analysis, doc->second.text, next_uri, version)}});
      if (IsCurrent(doc->second)) {
        for (auto it = waiting_.begin(); it != waiting_.end();) {
          if (it->uri == next_uri) {
            Json reply = {{"jsonrpc", "2.0"}, {"id", it->id}};
            try {
              reply["result"] = Answer(it->method, it->params, doc->second);
            } catch (const std::exception& e) {
              // Never the end of the analysis thread: the request's error.
              reply["error"] = {{"code", kInvalidParams},
                                {"message", std::string("tierlint lsp: ") + e.what()}};
            }
            out.push_back(std::move(reply));
            it = waiting_.erase(it);
          } else {
            ++it;
          }
        }
      }
      lock.unlock();
      for (const Json& message : out) Send(message);
      lock.lock();
    }
  }

  const LspServerOptions& options_;
  DocumentAnalyzer* analyzer_;
  std::thread worker_;
  bool initialized_ = false;         // reader thread only
  bool shutdown_requested_ = false;  // reader thread only
  std::mutex output_mutex_;          // one message on the wire at a time

  std::mutex mutex_;  // guards everything below
  std::condition_variable wake_;
  std::map<std::string, Document> documents_;  // by URI
  std::vector<Waiting> waiting_;
  LspSettings settings_;
  uint64_t settings_generation_ = 0;
  bool stopping_ = false;
};

}  // namespace

int ServeLanguageServer(const LspServerOptions& options) {
  // A client that goes away mid-write is the end of the session, not a signal.
  std::signal(SIGPIPE, SIG_IGN);
  auto models = LoadModels(options.models_dir);
  if (!models) {
    std::cerr << models.error() << "\n";
    return 2;
  }
  // Created before the worker thread starts (the pool forks).
  IsolationOptions isolation;
  isolation.max_workers = 1;
  isolation.timeout_seconds = options.timeout_seconds;
  std::unique_ptr<CompilerPool> pool;
  if (auto created = CompilerPool::Create(isolation)) {
    pool = std::move(created.value());
  } else {
    std::cerr << "tierlint: warning: " << created.error() << "; compiling in-process\n";
  }
  DocumentAnalyzer analyzer(std::move(models.value()), pool.get());
  Server server(options, &analyzer);
  return server.Serve();
}

}  // namespace tierlint
