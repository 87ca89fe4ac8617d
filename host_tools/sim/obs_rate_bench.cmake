# bench_sim_obs_rate: the online controller on the paper's three paths with one observation
# per decision step (1 Hz) and with ten (10 Hz), the same noise on each observation (the
# simulator's default variance, 5 m^2 per axis), the same seeds. Prints per path
#   rmse_online_<path>_obs_1hz_m, rmse_online_<path>_obs_10hz_m,
#   obs_10hz_minus_1hz_<path>_m   (negative: the faster fixes track closer)
# cmake -DMDPTRACK=<mdptrack> -DSEEDS=<n> -P obs_rate_bench.cmake
set(paths cycloid arrowhead zigzag)
foreach(rate 1 10)
  execute_process(
    COMMAND ${MDPTRACK} sim --scenario ${paths} --controller online --seeds ${SEEDS}
      --obs-rate ${rate}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sim --obs-rate ${rate} exited ${rc}:\n${err}")
  endif()
  foreach(path IN LISTS paths)
    # The simulator prints RMSEs with exactly three decimals; anything else is refused, so the
    # difference below, taken in whole thousandths, is exact.
    if(NOT out MATCHES "rmse_online_${path}_m: ([0-9]+)\\.([0-9][0-9][0-9])\n")
      message(FATAL_ERROR "sim --obs-rate ${rate} printed no rmse_online_${path}_m with three "
        "decimals:\n${out}")
    endif()
    set(whole_m "${CMAKE_MATCH_1}")
    set(thousandths "${CMAKE_MATCH_2}")
    message("rmse_online_${path}_obs_${rate}hz_m: ${whole_m}.${thousandths}")
    # Leading zeros stripped, so that math() reads decimal digits only.
    string(REGEX REPLACE "^0+([0-9])" "\\1" thousandths "${thousandths}")
    math(EXPR rmse_${path}_${rate}_mm "${whole_m} * 1000 + ${thousandths}")
  endforeach()
endforeach()
foreach(path IN LISTS paths)
  math(EXPR diff "${rmse_${path}_10_mm} - ${rmse_${path}_1_mm}")
  if(diff LESS 0)
    math(EXPR mag "-${diff}")
    set(sign "-")
  else()
    set(mag ${diff})
    set(sign "")
  endif()
  math(EXPR whole "${mag} / 1000")
  math(EXPR frac "${mag} % 1000")
  string(LENGTH "${frac}" len)
  while(len LESS 3)
    set(frac "0${frac}")
    string(LENGTH "${frac}" len)
  endwhile()
  message("obs_10hz_minus_1hz_${path}_m: ${sign}${whole}.${frac}")
endforeach()
