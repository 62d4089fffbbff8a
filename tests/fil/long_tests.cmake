# Read by CTest after the discovered tests: the two full scenarios on the firmware are the longest
# tests, so they start first and the others fill the second core around them (a fresh build tree
# has no timing data for CTest to order by).
set_tests_properties(fil.FirmwareInTheLoop.ScenarioOneAgreesWithTheNativeLoop
                     fil.FirmwareInTheLoop.ScenarioTwoAgreesWithTheNativeLoop PROPERTIES COST 1000)
