# `flexwave transfer` on the box: the tables exist, one row per method, period, field and mode,
# and LF-S keeps the structural generalized forces within 1 % of the fluid ones.
foreach(f generalized_forces.csv fluid_modes.vtu summary.json)
  if(NOT EXISTS ${DIR}/${f})
    message(FATAL_ERROR "missing ${DIR}/${f}")
  endif()
endforeach()
file(STRINGS ${DIR}/generalized_forces.csv lines)
list(GET lines 0 header)
if(NOT header STREQUAL
   "method,field,period_s,heading_deg,mode,fluid_re,fluid_im,structure_re,structure_im")
  message(FATAL_ERROR "generalized_forces.csv header: ${header}")
endif()
list(LENGTH lines n)
# 4 methods x 13 periods x (6 radiation + 3 diffraction fields) x 6 modes + header
if(NOT n EQUAL 2809)
  message(FATAL_ERROR "generalized_forces.csv has ${n} lines, expected 2809")
endif()
file(READ ${DIR}/summary.json summary)
string(JSON lfs GET "${summary}" methods LF-S worst_generalized_force_difference)
if(lfs GREATER 0.01)
  message(FATAL_ERROR "LF-S generalized forces differ by ${lfs} (limit 0.01)")
endif()
