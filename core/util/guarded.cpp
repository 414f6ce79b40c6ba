#include "core/util/guarded.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <unordered_set>

namespace lintel {

namespace {
std::atomic<int> armed_count{0};
std::mutex armed_mu;
std::unordered_set<std::string>& Armed() {
  static std::unordered_set<std::string> armed;
  return armed;
}
}  // namespace

bool RunGuarded(const std::string& name, const std::function<void()>& body,
                const ErrorSink& on_error) {
  std::string what;
  try {
    body();
    return true;
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "unknown exception";
  }
  if (on_error) {
    // The sink must not throw either: a throwing sink is reported nowhere, but the thread lives.
    try {
      on_error(name + ": " + what);
    } catch (...) {
    }
  }
  return false;
}

std::thread GuardedThread(std::string name, std::function<void()> body, ErrorSink on_error) {
  return std::thread([name = std::move(name), body = std::move(body),
                      on_error = std::move(on_error)] { RunGuarded(name, body, on_error); });
}

void FaultPoint(const char* name) {
  if (armed_count.load(std::memory_order_relaxed) == 0) return;
  std::lock_guard lock(armed_mu);
  if (Armed().erase(name) == 0) return;
  armed_count.fetch_sub(1);
  throw std::runtime_error(std::string("injected fault in the ") + name);
}

void ArmFault(const std::string& name) {
  std::lock_guard lock(armed_mu);
  if (Armed().insert(name).second) armed_count.fetch_add(1);
}

}  // namespace lintel
