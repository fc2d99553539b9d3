#include "io/assimp_log.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Logger.hpp>

#include <mutex>

namespace silimp {
namespace {

// The importing thread's list (null: not capturing).
thread_local std::vector<std::string>* t_assimpErrors = nullptr;

class CaptureLogger : public Assimp::Logger {
 public:
  CaptureLogger() : Assimp::Logger(Assimp::Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* message) override { keep(message); }
  void OnError(const char* message) override { keep(message); }
  static void keep(const char* message) {
    if (t_assimpErrors) t_assimpErrors->emplace_back(message);
  }
};

void installLogger() {
  static std::once_flag once;
  static CaptureLogger logger;
  std::call_once(once, [] { Assimp::DefaultLogger::set(&logger); });
}

// Logged messages that mean the data read is not the data in the file
// (a wrong count in an OFF header is logged, then the import goes on).
bool isDataLoss(const std::string& m) {
  static const char* const kFatal[] = {"out of range", "is incorrect", "unexpected EOF", "too small", "Invalid number",
                                       "not yet complete", "was expected", "more than 3 vertices", "zero indices"};
  for (const char* f : kFatal)
    if (m.find(f) != std::string::npos) return true;
  return false;
}

}  // namespace

AssimpLogCapture::AssimpLogCapture() {
  installLogger();
  previous_ = t_assimpErrors;
  t_assimpErrors = &messages_;
}

AssimpLogCapture::~AssimpLogCapture() { t_assimpErrors = previous_; }

const std::string* AssimpLogCapture::firstDataLoss() const {
  for (const std::string& m : messages_)
    if (isDataLoss(m)) return &m;
  return nullptr;
}

}  // namespace silimp
