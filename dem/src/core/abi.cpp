// The ABI stamp of libclamdem (see dem/core/abi.hpp).
#include "dem/core/abi.hpp"

#include "dem/core/abi_stamp.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace dem {

const char* abi_stamp() noexcept { return CLAMDEM_ABI_STAMP; }

void check_abi(const char* compiled_with, const char* who)
{
    if (compiled_with != nullptr && std::strcmp(compiled_with, abi_stamp()) == 0) return;
    throw std::runtime_error(std::string(who ? who : "this program") + " was compiled against other dem/ headers (ABI stamp " +
                             (compiled_with ? compiled_with : "none") + ") than the libclamdem it loaded (ABI stamp " +
                             abi_stamp() +
                             "): the headers changed since one of the two was built. Rebuild both with ./Allwmake.");
}

}  // namespace dem
