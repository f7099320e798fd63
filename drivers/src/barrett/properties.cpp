// Property tables by firmware version, from devices.md §A "Property IDs".
#include "drivers/barrett/properties.hpp"

namespace drivers::barrett {
namespace {

struct Entry {
  Property property;
  std::uint8_t wire_id;
  std::string_view name;
};

// VERS >= 132 (and >= 175 for IHIT, >= 142 for TACT).
constexpr std::array<Entry, kPropertyCount> kModernTable{{
    {Property::vers, 0, "VERS"},      {Property::role, 1, "ROLE"},
    {Property::id, 3, "ID"},          {Property::error, 4, "ERROR"},
    {Property::stat, 5, "STAT"},      {Property::mode, 8, "MODE"},
    {Property::temp, 9, "TEMP"},      {Property::otemp, 11, "OTEMP"},
    {Property::therm, 20, "THERM"},   {Property::vbus, 21, "VBUS"},
    {Property::imotor, 22, "IMOTOR"}, {Property::sg, 25, "SG"},
    {Property::grpa, 26, "GRPA"},     {Property::grpb, 27, "GRPB"},
    {Property::grpc, 28, "GRPC"},     {Property::cmd, 29, "CMD"},
    {Property::save, 30, "SAVE"},     {Property::load, 31, "LOAD"},
    {Property::def, 32, "DEF"},       {Property::t, 42, "T"},
    {Property::mt, 43, "MT"},         {Property::v, 44, "V"},
    {Property::mv, 45, "MV"},         {Property::mcv, 46, "MCV"},
    {Property::mov, 47, "MOV"},       {Property::p, 48, "P"},
    {Property::dp, 50, "DP"},         {Property::e, 52, "E"},
    {Property::ot, 54, "OT"},         {Property::ct, 56, "CT"},
    {Property::m, 58, "M"},           {Property::ds, 60, "DS"},
    {Property::cts, 68, "CTS"},       {Property::pidx, 70, "PIDX"},
    {Property::hsg, 71, "HSG"},       {Property::lsg, 72, "LSG"},
    {Property::ivel, 73, "IVEL"},     {Property::ioff, 74, "IOFF"},
    {Property::hold, 77, "HOLD"},     {Property::tstop, 78, "TSTOP"},
    {Property::kp, 79, "KP"},         {Property::kd, 80, "KD"},
    {Property::ki, 81, "KI"},         {Property::accel, 82, "ACCEL"},
    {Property::jidx, 85, "JIDX"},     {Property::ipnm, 86, "IPNM"},
    {Property::poles, 90, "POLES"},   {Property::jp, 96, "JP"},
    {Property::tie, 100, "TIE"},      {Property::tact, 106, "TACT"},
    {Property::ihit, 108, "IHIT"},
}};

constexpr bool table_is_in_enum_order() {
  for (std::size_t i = 0; i < kModernTable.size(); ++i) {
    if (static_cast<std::size_t>(kModernTable[i].property) != i) {
      return false;
    }
  }
  return true;
}
static_assert(table_is_in_enum_order(), "kModernTable must list properties in enum order");

constexpr std::int32_t kFirstModernVersion = 132;
constexpr std::int32_t kFirstTactVersion = 142;
constexpr std::int32_t kFirstIhitVersion = 175;
constexpr std::int32_t kFirstVersionWithP48 = 61;
constexpr std::uint8_t kOldHoldId = 94;
constexpr std::uint8_t kAncientPId = 26;

}  // namespace

std::string_view property_name(Property property) noexcept {
  const auto index = static_cast<std::size_t>(property);
  return index < kPropertyCount ? kModernTable[index].name : std::string_view("?");
}

bool is_32_bit(Property property) noexcept {
  switch (property) {
    case Property::p:
    case Property::dp:
    case Property::e:
    case Property::ot:
    case Property::ct:
    case Property::m:
    case Property::cts:
    case Property::jp:
      return true;
    default:
      return false;
  }
}

std::optional<std::uint8_t> PropertyTable::id(Property property) const noexcept {
  const auto index = static_cast<std::size_t>(property);
  if (index >= kPropertyCount || ids_[index] == kAbsent) {
    return std::nullopt;
  }
  return ids_[index];
}

std::optional<Property> PropertyTable::property_of(std::uint8_t wire_id) const noexcept {
  for (std::size_t i = 0; i < kPropertyCount; ++i) {
    if (ids_[i] == wire_id) {
      return static_cast<Property>(i);
    }
  }
  return std::nullopt;
}

PropertyTable property_table_for_version(std::int32_t firmware_version) noexcept {
  PropertyTable table;
  table.firmware_version_ = firmware_version;
  const auto set = [&table](Property property, std::uint8_t wire_id) {
    table.ids_[static_cast<std::size_t>(property)] = wire_id;
  };
  if (firmware_version < kFirstVersionWithP48) {
    for (Property property :
         {Property::vers, Property::role, Property::id, Property::error, Property::stat}) {
      set(property, kModernTable[static_cast<std::size_t>(property)].wire_id);
    }
    set(Property::p, kAncientPId);
    return table;
  }
  for (const Entry& entry : kModernTable) {
    set(entry.property, entry.wire_id);
  }
  if (firmware_version < kFirstModernVersion) {
    set(Property::hold, kOldHoldId);
  }
  if (firmware_version < kFirstTactVersion) {
    table.ids_[static_cast<std::size_t>(Property::tact)] = PropertyTable::kAbsent;
  }
  if (firmware_version < kFirstIhitVersion) {
    table.ids_[static_cast<std::size_t>(Property::ihit)] = PropertyTable::kAbsent;
  }
  return table;
}

PropertyTable monitor_property_table() noexcept {
  return property_table_for_version(0);
}

}  // namespace drivers::barrett
