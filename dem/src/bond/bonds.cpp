#include "dem/bond/bonds.hpp"

#include <stdexcept>
#include <string>

namespace dem {

void BondStore::add(Index ia, Index ib, int t, double rb, const Vec3& xa, const Vec3& xb)
{
    if (ia == ib)
        throw std::invalid_argument("BondStore::add: a bond joins two particles, but both ends are particle "
                                    + std::to_string(ia));
    a.push_back(ia);
    b.push_back(ib);
    type.push_back(t);
    broken.push_back(0);
    radius.push_back(rb);
    const Vec3 d = xb - xa;
    length0.push_back(d.norm());
    Fn.push_back(0.0);
    Fs.push_back(Vec3::Zero());
    Mt.push_back(0.0);
    Mb.push_back(Vec3::Zero());
    n_prev.push_back(d.normalized());
    utilisation.push_back(0.0);
    force_b.push_back(Vec3::Zero());
    torque_a.push_back(Vec3::Zero());
    torque_b.push_back(Vec3::Zero());
    ++edits;
}

void BondStore::clear()
{
    const std::uint64_t e = edits;
    *this = BondStore{};
    edits = e + 1;
}

}  // namespace dem
