sloshkit_add_test(NAME table_numeric_csv_test SOURCES numeric_csv_test.cpp units_test.cpp
  LIBS sloshkit::table LABELS unit)
