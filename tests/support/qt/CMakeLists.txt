#qt : the QtTests' sandbox for settings and standard paths.
add_library(lintel_test_support_qt STATIC qt_sandbox.cc)
    target_include_directories(lintel_test_support_qt PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(lintel_test_support_qt PUBLIC Qt6::Core)
            lintel_set_common(lintel_test_support_qt)
