# Unit and statistical tests of tessera::materials.
tessera_add_test(materials_chi2_test LABELS chi2 SOURCES chi2_test.cpp LIBS tessera::materials)
tessera_add_test(materials_furnace_test LABELS furnace SOURCES furnace_test.cpp
  LIBS tessera::materials)
tessera_add_test(materials_unit_test LABELS unit SOURCES unit_test.cpp coated_energy_test.cpp
  energy_tables_test.cpp shading_normal_test.cpp
  LIBS tessera::materials)
