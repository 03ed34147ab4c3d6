/*
 * aefin: version of the library, the tools and the table formats they write.
 * Header only; shared by the runtime and the offline tools.
 */
#ifndef AEFIN_RT_VERSION_H
#define AEFIN_RT_VERSION_H

#define AEF_VERSION_MAJOR 0
#define AEF_VERSION_MINOR 1
#define AEF_VERSION_PATCH 0
#define AEF_VERSION_STRING "0.1.0"

#endif /* AEFIN_RT_VERSION_H */
