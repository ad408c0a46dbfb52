# The numeric floors, one library per folder; each folder's CMakeLists.txt declares what it
# depends on, and dependencies point down only (docs/design.md section 2):
#   engine/   ppfxt::engine   the claim vocabulary, seeded sampling, rechecks, threads (lemmas)
#   proof/    ppfxt::proof    Arb balls, branch and bound, certificates, T_exact (engine, Arb)
#   control/  ppfxt::control  plant, controllers, simulation, scenarios, campaigns (engine, kernels)
#   report/   ppfxt::report   report files, campaign and scenario output, figures (control)
#   claims/   ppfxt::claims   the paper's claims, numeric and symbolic (proof, control, symbolic)
add_subdirectory(engine)
add_subdirectory(proof)
add_subdirectory(control)
add_subdirectory(report)
add_subdirectory(claims)
#   claim_files/ ppfxt::claim_files  claim files of `ppfxt check` (claims, symbolic)
add_subdirectory(claim_files)
