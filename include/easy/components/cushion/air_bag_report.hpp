#pragma once
/// EASY VPRINB, the air bags' printout (seed Vol. II §3.7.10): a readable report of the user's
/// element input arrays (dimensions, positions, perforations) and of the arrays ICB stored,
/// for an AB component.
///
///   easy::write_air_bag_report(std::cout, sys.component<"ab">());
///
/// Element geometry and forces as time histories are AB's monitor outputs mon_h1..6 (local
/// depth Z0), mon_b1..6 (footprint) and mon_f1..6 (vertical ground reaction) of the elements
/// in params.monitor, recorded like any output (the right-hand side stays allocation-free),
/// with mut_left/right and d_left/right for the lateral state; this function is for the set-up.

#include <cstddef>
#include <ostream>

#include "easy/components/cushion/air_bags.hpp"
#include "easy/components/cushion/trunk_report.hpp"

namespace easy {

inline void write_air_bag_report(std::ostream& os, const air_bags<double>& ab) {
  using detail::cushion::fixed;
  const auto& p = ab.parameters();
  os << "VPRINB: air_bags (AB), 2 bags, " << p.ic.size() << " element type(s), friction mu = "
     << fixed(p.friction, 0, 3) << "\n";
  std::size_t index = 0;
  for (const auto& bag : p.bags) {
    os << "  bag \"" << bag.name << "\" (outboard " << (bag.outboard > 0 ? "+y" : "-y") << "), "
       << bag.elements.size() << " elements, extra volume " << fixed(bag.extra_volume, 0, 3) << " ft^3\n"
       << "     j  type        x        y  attach_z    width\n";
    for (const auto& e : bag.elements)
      os << "  " << fixed(static_cast<double>(index++), 4, 0) << "  " << fixed(e.type, 4, 0) << " "
         << fixed(e.x, 8, 3) << " " << fixed(e.y, 8, 3) << " " << fixed(e.attach_z, 9, 3) << " "
         << fixed(e.width, 8, 3) << "\n";
    for (const auto& band : bag.holes)
      os << "    perforation \"" << band.name << "\": s " << fixed(band.s_begin, 0, 3) << " .. "
         << fixed(band.s_end, 0, 3) << " ft, " << fixed(band.open_area, 0, 5) << " ft^2/ft, footprint factor "
         << fixed(band.footprint_factor, 0, 2) << "\n";
  }
  for (const auto& t : ab.ic_tables()) {
    const auto& s = t.type().section;
    os << "  ICB arrays of \"" << t.name() << "\" (l = " << fixed(t.length(), 0, 3) << " ft, A = ("
       << fixed(s.outer_y, 0, 3) << ", " << fixed(s.outer_z, 0, 3) << "), B = (" << fixed(s.inner_y, 0, 3) << ", "
       << fixed(s.inner_z, 0, 3) << "), " << t.iterations() << " Newton iterations):\n"
       << "    free shape: H = " << fixed(t.free_height(), 0, 4) << " ft, A_x = " << fixed(t.free_area(), 0, 4)
       << " ft^2\n";
    for (auto q : {air_bag_element_table::footprint_q, air_bag_element_table::area_q,
                   air_bag_element_table::anchor_q}) {
      const auto& t2 = t.table(q);
      os << "    " << air_bag_element_table::quantity_names[q] << " over (Z0/l rows, MUT columns):\n"
         << "      Z0/l \\ MUT";
      for (std::size_t b = 0; b < t2.size(1); ++b) os << fixed(t2.breakpoints(1)[b], 8, 3);
      os << "\n";
      for (std::size_t a = 0; a < t2.size(0); ++a) {
        os << "      " << fixed(t2.breakpoints(0)[a], 9, 4) << " ";
        for (std::size_t b = 0; b < t2.size(1); ++b) os << fixed(t2.values()[a * t2.size(1) + b], 8, 4);
        os << "\n";
      }
    }
  }
}

}  // namespace easy
