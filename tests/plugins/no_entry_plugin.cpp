/* Test plugin (tests/test_planner_registry.cpp): a shared library without the entry points. */
extern "C" int ompl_manip_test_not_an_entry_point()
{
    return 42;
}
