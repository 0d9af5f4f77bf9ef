#pragma once
// The IDL files, compiled into the binary as text. Recorders store idl_text() (idl/thermolio.idl) as the
// `omgidl` schema of every MCAP channel so that any MCAP tool (Foxglove, @mcap/core) can decode the CDR
// messages; `thermolio-analyze foxglove` stores foxglove_idl_text() (idl/foxglove.idl) for the Foxglove
// channels it adds.
#include <string_view>

namespace thermolio::idl {
std::string_view idl_text();
std::string_view foxglove_idl_text();  // defined in thermolio_foxglove_idl
}  // namespace thermolio::idl
