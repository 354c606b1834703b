// Named surfaces with published water contact angles (static, advancing, receding) [deg],
// usable as "wetting": {"material": "ptfe"}. Values are typical room-temperature figures
// from the sources named; real surfaces vary with cleaning, roughness and ageing by several
// degrees. The model reaches only the calibrated range (data/contact_angle_calibration.csv):
// presets outside it are refused with their values, not silently clamped.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace shizuku::materials {

struct Material {
  std::string_view name;
  float static_deg, advancing_deg, receding_deg;
  std::string_view source;
  /// Advancing minus receding [deg].
  constexpr float hysteresis_deg() const { return advancing_deg - receding_deg; }
};

inline constexpr std::array<Material, 6> kMaterials{{
    {"clean_glass", 5.0f, 10.0f, 0.0f,
     "clean glass is wetted almost completely: de Gennes, Brochard-Wyart & Quere, Capillarity "
     "and Wetting Phenomena (2004), ch. 1"},
    {"glass", 30.0f, 40.0f, 20.0f,
     "ordinary (handled, air-exposed) soda-lime glass; typical sessile-drop values, e.g. "
     "Adamson & Gast, Physical Chemistry of Surfaces (1997), ch. X"},
    {"car_paint_wax", 90.0f, 100.0f, 75.0f,
     "waxed automotive clear coat; typical values of carnauba/polymer waxes on clear coat"},
    {"ptfe", 110.0f, 118.0f, 92.0f,
     "PTFE (Teflon), smooth: advancing ~115-120, receding ~90-95 deg; Johnson & Dettre, "
     "Adv. Chem. Ser. 43 (1964) 112; de Gennes et al. (2004)"},
    {"superhydrophobic", 155.0f, 158.0f, 150.0f,
     "a superhydrophobic coating (static > 150 deg, hysteresis < 10 deg): Quere, Annu. Rev. "
     "Mater. Res. 38 (2008) 71"},
    {"lotus_leaf", 160.0f, 162.0f, 158.0f,
     "Nelumbo nucifera leaf: Barthlott & Neinhuis, Planta 202 (1997) 1"},
}};

/// Fills in a wetting's static angle and hysteresis from the material where they are not
/// given (negative): angles given beside a material win.
inline void fill_in(const Material& m, float* static_deg, float* hysteresis_deg) {
  if (*static_deg < 0) *static_deg = m.static_deg;
  if (*hysteresis_deg < 0) *hysteresis_deg = m.hysteresis_deg();
}

/// Other names people give the same surfaces, and the preset each means.
inline constexpr std::array<std::array<std::string_view, 2>, 4> kAliases{{
    {"teflon", "ptfe"},
    {"lotus", "lotus_leaf"},
    {"waxed_car_paint", "car_paint_wax"},
    {"superhydrophobic_coating", "superhydrophobic"},
}};

/// The name as presets are spelled: lower case, with '_' for spaces and '-'.
inline std::string canonical_name(std::string_view name) {
  std::string n(name);
  for (char& ch : n) {
    if (ch == ' ' || ch == '-') ch = '_';
    if (ch >= 'A' && ch <= 'Z') ch = char(ch - 'A' + 'a');
  }
  for (const auto& a : kAliases)
    if (n == a[0]) return std::string(a[1]);
  return n;
}

/// The preset of that name (any case, '-' or ' ' for '_', or an alias such as "teflon"), or
/// nullptr.
inline const Material* find(std::string_view name) {
  const std::string n = canonical_name(name);
  for (const Material& m : kMaterials)
    if (m.name == n) return &m;
  return nullptr;
}

}  // namespace shizuku::materials
