#include "body_table.hpp"

#include "app/atomic_write.hpp"

namespace isph {

template <int D>
void BodyTable::sample(const Params<D>& prm, const SimState<D>& s) {
    if (text_.empty()) {
        text_ = D == 2 ? "time [s],body,x [m],y [m],angle [rad],vx [m/s],vy [m/s],omega [rad/s],"
                         "Fx [N/m],Fy [N/m],torque [N]\n"
                       : "time [s],body,x [m],y [m],z [m],angle [rad],qw,qx,qy,qz,vx [m/s],"
                         "vy [m/s],vz [m/s],wx [rad/s],wy [rad/s],wz [rad/s],Fx [N],Fy [N],Fz [N],"
                         "Tx [N m],Ty [N m],Tz [N m]\n";
    }
    auto vec = [&](const auto& v) {
        std::string o;
        for (int d = 0; d < v.size(); ++d) o += "," + shortest(v[d]);
        return o;
    };
    for (std::size_t b = 0; b < prm.bodies.size(); ++b) {
        const BodyState<D>& st = s.bodies[b];
        std::string row = shortest(s.time) + "," + prm.bodies[b].name + vec(st.centre);
        if constexpr (D == 2) {
            row += "," + shortest(st.orientation) + vec(st.velocity) + "," + shortest(st.omega) +
                   vec(st.force) + "," + shortest(st.torque);
        } else {
            const auto& q = st.orientation;
            row += "," + shortest(Rotation<3>::angle(q)) + "," + shortest(q.w()) + "," +
                   shortest(q.x()) + "," + shortest(q.y()) + "," + shortest(q.z()) +
                   vec(st.velocity) + vec(st.omega) + vec(st.force) + vec(st.torque);
        }
        text_ += row + "\n";
    }
}

void BodyTable::write(const std::string& path) const { write_file_atomically(path, text_); }

template void BodyTable::sample<2>(const Params<2>&, const SimState<2>&);
template void BodyTable::sample<3>(const Params<3>&, const SimState<3>&);

}  // namespace isph
