# table: the one reader of numeric CSV tables with a `name [unit]` header (histories, torque and
# rate tables) and the check and SI conversion of their units. Standard library only, so that
# every module above it (coupling, identify, sizing, the slosh command) reads tables the same way.
add_library(sloshkit_table
  src/numeric_csv.cpp
  src/units.cpp
)
add_library(sloshkit::table ALIAS sloshkit_table)
target_include_directories(sloshkit_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sloshkit_table PRIVATE sloshkit_warnings)
