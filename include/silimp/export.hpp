// What libsilimp.so exports: the public API only (the library is built with
// hidden visibility and its internal static libraries' symbols excluded).
#pragma once

#define SILIMP_API __attribute__((visibility("default")))
