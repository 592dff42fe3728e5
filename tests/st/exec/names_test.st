(* Conformance: identifiers that are C++ keywords or names the generated code
   uses, declared next to the spelling stc would mangle them to (`new` and
   `new_`). Each must stay its own variable. The emitter tests also compile
   this file with -Wall -Wextra -Werror. *)

TYPE
  E_Kind : (auto, auto_, delete) := auto_;
  ST_Pair : STRUCT
    template : INT := 1;
    template_ : INT := 2;
    template_1 : INT := 3;
  END_STRUCT;
END_TYPE

VAR_GLOBAL
  new : DINT := 10;
  new_ : DINT := 20;
END_VAR

FUNCTION_BLOCK FB_Names
  VAR_INPUT new : INT; new_ : INT; END_VAR
  VAR_OUTPUT template : INT; template_ : INT; END_VAR
  VAR stc_x : INT; stc_x_ : INT; body : INT; body_ : INT; END_VAR
  stc_x := new * 10;
  stc_x_ := new_ * 10;
  body := stc_x + 1;
  body_ := stc_x_ + 1;
  template := body;
  template_ := body_;
END_FUNCTION_BLOCK

FUNCTION F_Names : INT
  VAR_INPUT template : INT; template_ : INT; END_VAR
  VAR new : INT; new_ : INT; END_VAR
  new := template * 100;
  new_ := template_;
  F_Names := new + new_;
END_FUNCTION

FUNCTION F_Globals : DINT
  VAR_EXTERNAL new : DINT; new_ : DINT; END_VAR
  new := new + 1;
  F_Globals := new * 1000 + new_;
END_FUNCTION

TEST 'FB inputs, outputs and locals named new/new_, template/template_, stc_x/stc_x_, body/body_'
  VAR fb : FB_Names; END_VAR
  fb(new := 1, new_ := 2);
  ASSERT_EQ(fb.template, 11);
  ASSERT_EQ(fb.template_, 21);
  ASSERT_EQ(fb.stc_x, 10);
  ASSERT_EQ(fb.stc_x_, 20);
  ASSERT_EQ(fb.body, 11);
  ASSERT_EQ(fb.body_, 21);
END_TEST

TEST 'function parameters and locals named template/template_, new/new_'
  ASSERT_EQ(F_Names(template := 3, template_ := 4), 304);
END_TEST

TEST 'globals named new and new_ are two variables'
  ASSERT_EQ(F_Globals(), 11020);
  ASSERT_EQ(new, 11);
  ASSERT_EQ(new_, 20);
END_TEST

TEST 'struct members template, template_, template_1 and enumeration values auto, auto_, delete'
  VAR p : ST_Pair; k : E_Kind; END_VAR
  ASSERT_EQ(p.template, 1);
  ASSERT_EQ(p.template_, 2);
  ASSERT_EQ(p.template_1, 3);
  p.template := 7;
  ASSERT_EQ(p.template_, 2);
  ASSERT_TRUE(k = auto_);
  ASSERT_FALSE(k = auto);
  k := auto;
  ASSERT_TRUE(k <> auto_);
  k := E_Kind#delete;
  ASSERT_TRUE(k <> auto AND k <> auto_);
END_TEST
