// Work done on a BackgroundWorker reports back to the window that asked for it: PostToUi
// runs `f` on `receiver`'s thread, from its event loop. If the receiver is gone by then, Qt drops
// the call, so a late result never reaches a closed dialog.
#pragma once

#include <QMetaObject>
#include <QObject>
#include <utility>

namespace lintel {

template <typename F>
void PostToUi(QObject* receiver, F&& f) {
  QMetaObject::invokeMethod(receiver, std::forward<F>(f), Qt::QueuedConnection);
}

}  // namespace lintel
