% ppfxt_expect_error(id, f, what): calls f() and checks that it raises the error identifier id;
% returns 1 on failure.
function r = ppfxt_expect_error(id, f, what)
  try
    f();
    r = ppfxt_check(false, sprintf('%s: no error (expected %s)', what, id));
  catch err
    r = ppfxt_check(strcmp(err.identifier, id), ...
              sprintf('%s: error %s (%s)', what, err.identifier, err.message));
  end
end
