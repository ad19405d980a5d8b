# Faults over a real network of namespaces (net_test.sh; needs root, nftables and iproute2).
set(net_cases kill-rejoin partition monitor-restart world-restart lockstep-loss realtime-world-loss
  secure-loss)
foreach(scenario fig9 team4)
  foreach(loss 0 10 30 50)
    list(APPEND net_cases loss-${scenario}-${loss})
  endforeach()
endforeach()
# The same losses with best-effort UAV states (comm.radio), on the larger team.
foreach(loss 10 30 50)
  list(APPEND net_cases loss-team4-${loss}-be)
endforeach()
foreach(case IN LISTS net_cases)
  add_test(NAME net_${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/net_test.sh ${case} $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
  # Each case starts 4-6 processes: two at a time on a 2-core machine at most.
  set_tests_properties(net_${case} PROPERTIES TIMEOUT 300 LABELS net PROCESSORS 2)
endforeach()
# The real network against the link model, once at 30 % loss with each radio QoS: the bench
# script of docs/reliability.md, in its --check mode (a whole fig9 mission per QoS, about 70 s:
# with 200 s, 10 wall seconds at x20, a UAV once did not discover its teammate in time).
add_test(NAME net_vs_model
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/net_vs_model.sh $<TARGET_FILE_DIR:uavcov>
    ${CMAKE_CURRENT_BINARY_DIR}/net_vs_model --repeats 1 --loss 30 --check)
set_tests_properties(net_vs_model PROPERTIES TIMEOUT 300 LABELS net PROCESSORS 2)
