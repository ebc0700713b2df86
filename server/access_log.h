// One access-log line per request, on stderr, as text or JSON (--log-format).
#pragma once

#include <httplib.h>

#include "server/options.h"
#include "server/request_context.h"

namespace glint {

void write_access_log(LogFormat format, const httplib::Request& req, const httplib::Response& res,
                      const RequestContext& context, double total_ms);

}  // namespace glint
