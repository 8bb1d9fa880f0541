/* Symbol visibility: the library is built with hidden visibility and only
 * what carries JP_API is exported. */
#ifndef JETPACK_EXPORT_H
#define JETPACK_EXPORT_H

#if defined(JP_BUILDING_LIB) && defined(__GNUC__)
#define JP_API __attribute__((visibility("default")))
#else
#define JP_API
#endif

#endif
