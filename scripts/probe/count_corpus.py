#!/usr/bin/env python3
"""Counts the bad-input corpus at a commit (docs/errors.md, "The bad-input corpus").

    scripts/probe/count_corpus.py [REV]      (default HEAD)

A case is one refusal asserted by a test: a bagnold_cli_test / bagnold_cli_result_test
expecting exit 2 in tests/cli/*.cmake and CMakeLists.txt (a foreach counts once per
item), a bagnold_preset_case, a bagnold_cli_empty_test, an add_test of a cli.corpus_
case, an ErrorCase of the StyleErrors table (tests/plugin/test_styles.cpp) and an entry
of LiggghtsStyles.BadArgumentsNameTheArgument (tests/liggghts/test_liggghts.cpp).
Tests expecting exit 0 are valid controls, counted apart.
"""
import re,subprocess,sys
rev=sys.argv[1] if len(sys.argv) > 1 else 'HEAD'
def show(path):
    r=subprocess.run(['git','show',f'{rev}:{path}'],capture_output=True,text=True)
    return r.stdout if r.returncode==0 else ''
cli=0; cli_ok=0
for f in ['tests/cli/CMakeLists.txt','tests/cli/ed_cli.cmake','tests/cli/corpus.cmake']:
    s=show(f)
    # foreach(... IN ITEMS a b c) wrapping a bagnold_cli_*test: count items
    lines=s.split('\n')
    i=0
    while i<len(lines):
        l=lines[i]
        m=re.match(r'\s*foreach\(\w+ IN ITEMS (.*)\)',l)
        if m:
            items=len(m.group(1).split()); 
            j=i+1; body=[]
            while not lines[j].strip().startswith('endforeach'): body.append(lines[j]); j+=1
            b='\n'.join(body)
            k=len(re.findall(r'bagnold_cli_(?:result_)?test\(\S+ 2 ',b))
            cli+=items*k
            i=j+1; continue
        if re.match(r'\s*bagnold_cli_(result_)?test\(\S+ 2 ',l): cli+=1
        elif re.match(r'\s*bagnold_cli_(result_)?test\(\S+ 0 ',l): cli_ok+=1
        elif re.match(r'\s*bagnold_preset_case\(',l): cli+=1
        elif re.match(r'\s*bagnold_cli_empty_test\(',l): cli+=1
        elif re.match(r'\s*add_test\(NAME cli\.corpus_',l): cli+=1
        i+=1
st=show('tests/plugin/test_styles.cpp')
m=st[st.find('Arguments, StyleErrors'):]
styles=len(re.findall(r'ErrorCase\{',m))
lg=show('tests/liggghts/test_liggghts.cpp')
m=lg[lg.find('const std::vector<Case> cases'):]
m=m[:m.find('};')]
lig=len(re.findall(r'^\s*\{"',m,re.M))
print(f'{rev}: cli refusals {cli} (+{cli_ok} valid controls), LAMMPS styles {styles}, LIGGGHTS styles {lig}, total {cli+styles+lig}')
