# ppfxt::symbolic (GiNaC expressions, derivations, identity proofs, code generator) and the
# ppfxt-codegen executable run at build time. Filled in by the symbolic work (issue 3).
