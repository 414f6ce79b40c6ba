// Workers that never take the program down. An exception escaping a worker thread would end
// the whole program with std::terminate (the laser then stays as it was, the glove silent);
// instead the exception becomes a message for `on_error`, which makes it visible (a banner, a
// log line, a failed result) while the program stays up.
//
// Fault points let a test throw inside any named worker: ArmFault("frame grabber") makes the
// next FaultPoint("frame grabber") throw. Unarmed, a fault point is one relaxed atomic load.
#pragma once

#include <functional>
#include <string>
#include <thread>

namespace lintel {

using ErrorSink = std::function<void(const std::string& message)>;

// Runs `body`; an exception from it goes to `on_error` as "NAME: WHAT". True when it ran clean.
bool RunGuarded(const std::string& name, const std::function<void()>& body,
                const ErrorSink& on_error);

// A thread whose body is RunGuarded: it ends at the exception, reported, and can be joined.
std::thread GuardedThread(std::string name, std::function<void()> body, ErrorSink on_error);

void FaultPoint(const char* name);
void ArmFault(const std::string& name);  // for tests: the next FaultPoint(name) throws

}  // namespace lintel
