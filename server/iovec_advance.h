// After a sendmsg() that took `sent` bytes: the parts sent whole are dropped
// from the front of the message, and the one sent in part starts after what
// went. Shared by the worker frames (server/protocol.cpp) and the HTTP
// responses (server/http_server.cpp).
#pragma once

#include <sys/socket.h>

#include <cstddef>

namespace glint {

inline void advance_past_sent(msghdr& message, std::size_t sent) {
  while (message.msg_iovlen > 0 && sent >= message.msg_iov->iov_len) {
    sent -= message.msg_iov->iov_len;
    ++message.msg_iov, --message.msg_iovlen;
  }
  if (message.msg_iovlen > 0) {
    message.msg_iov->iov_base = static_cast<char*>(message.msg_iov->iov_base) + sent;
    message.msg_iov->iov_len -= sent;
  }
}

}  // namespace glint
