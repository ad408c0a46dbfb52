% ppfxt_check(ok, what): prints "ok   WHAT" or "FAIL WHAT"; returns 1 on failure (the check
% scripts of this folder add it to their failure count).
function r = ppfxt_check(ok, what)
  if ok
    printf('ok   %s\n', what);
  else
    printf('FAIL %s\n', what);
  end
  r = !ok;
end
