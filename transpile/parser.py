"""Recursive-descent parser for GLSL ES 3.00 fragment shaders, pycparser-style.

Each `_rule` method carries its grammar rule in its docstring. Comments ride on the
tokens (see lexer.py); a statement or declaration claims the comments before its first
token, and the comments after its last token on the same line.
"""
from __future__ import annotations

from . import ast as A
from .errors import FormaError, Pos
from .lexer import Token, tokenize
from .preprocess import preprocess
from .types import BASIC_TYPES

STORAGE = {"const", "uniform", "in", "out", "inout", "centroid", "flat", "smooth",
           "invariant", "highp", "mediump", "lowp"}
PRECISIONS = {"highp", "mediump", "lowp"}
ASSIGN_OPS = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="}
BINARY_PREC = [  # lowest first
    {"||"}, {"^^"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="},
    {"<", ">", "<=", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"},
]
REFUSED = {  # reserved in ES 3.00, or outside what the FORMA front end carries
    "attribute", "varying", "sampler3D", "samplerCube", "buffer", "shared",
    "asm", "class", "union", "enum", "typedef", "template", "this", "goto", "inline",
    "noinline", "volatile", "public", "static", "extern", "external", "interface",
    "long", "short", "double", "half", "fixed", "unsigned", "superp", "input", "output",
    "sizeof", "cast", "namespace", "using",
}


class Parser:
    def __init__(self, src: str, keep_constants: bool = True):
        self.toks = preprocess(tokenize(src), keep_constants)
        self.i = 0
        self.structs: set[str] = set()
        # a block's variables named like a struct (`material material;`): in that block
        # the name is the variable's, as GLSL ES hides the type (ES 3.00 4.2, scoping)
        self.hidden: list[set] = []
        self.stray: list = []  # comments inside expressions, given to their statement

    # ---- token plumbing --------------------------------------------------------------
    def peek(self, k: int = 0) -> Token:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def next(self) -> Token:
        tok = self.toks[self.i]
        self.stray.extend(tok.comments)
        tok.comments = []
        if tok.kind != "eof":
            self.i += 1
        return tok

    def at(self, text: str, k: int = 0) -> bool:
        t = self.peek(k)
        return t.text == text and t.kind in ("punct", "ident")

    def accept(self, text: str) -> bool:
        if self.at(text):
            self.next()
            return True
        return False

    def expect(self, text: str, what: str = "") -> Token:
        if not self.at(text):
            raise self.error(f"expected '{text}'{' ' + what if what else ''}, found {self.describe()}")
        return self.next()

    def describe(self, tok: Token | None = None) -> str:
        tok = tok or self.peek()
        return "end of file" if tok.kind == "eof" else f"'{tok.text}'"

    def error(self, msg: str, tok: Token | None = None) -> FormaError:
        return FormaError(msg, pos=(tok or self.peek()).pos)

    def ident(self, what: str = "a name") -> Token:
        tok = self.peek()
        if tok.kind != "ident" or self.is_type_name(tok.text) or tok.text in STORAGE:
            raise self.error(f"expected {what}, found {self.describe()}")
        if tok.text in REFUSED:
            raise self.error(f"'{tok.text}' is reserved in GLSL ES 3.00")
        if "__" in tok.text:
            raise self.error(f"'{tok.text}': names containing '__' are reserved in GLSL ES 3.00")
        return self.next()

    def is_type_name(self, name: str) -> bool:
        return name in BASIC_TYPES or name == "struct" or (
            name in self.structs and not any(name in h for h in self.hidden))

    # ---- layout: comments and blank lines -------------------------------------------
    def begin(self) -> tuple[Token, list, int]:
        tok = self.peek()
        comments, tok.comments = tok.comments, []
        return tok, comments, len(self.stray)

    def finish(self, node, start: tuple[Token, list, int]):
        tok, comments, mark = start
        node.pos = node.pos or tok.pos
        node.comments = comments + self.stray[mark:]
        del self.stray[mark:]
        node.blank = tok.blank_before
        node.gap = tok.gap
        nxt = self.peek()
        node.trailing = [c for c in nxt.comments if not c.own_line]
        if node.trailing:
            nxt.comments = [c for c in nxt.comments if c.own_line]
            # the next node's paragraph break is the one before its own comments
            nxt.blank_before = nxt.comments[0].blank_before if nxt.comments else nxt.gap
            nxt.gap = nxt.gap and bool(nxt.comments)
        return node

    # ---- translation unit ------------------------------------------------------------
    def parse(self) -> A.Unit:
        """translation_unit : external_declaration*"""
        decls = []
        while self.peek().kind != "eof":
            decls.append(self._external_declaration())
        end = self.peek()
        unit = A.Unit(decls, end.comments + self.stray, pos=Pos(1, 1))
        return unit

    def _external_declaration(self):
        """external_declaration : preprocessor | precision_statement | function_definition
                                | declaration ';'"""
        start = self.begin()
        tok = start[0]
        if tok.kind == "preproc":
            self.next()
            return self.finish(self._preproc(tok), start)
        if self.at("precision"):
            return self.finish(self._precision(), start)
        quals = self._qualifiers()
        type_ = self._type_spec()
        if self.peek().kind == "ident" and self.at("(", 1):
            return self.finish(self._function(quals, type_), start)
        decl = self._declarators(quals, type_)
        self.expect(";", "after a declaration")
        return self.finish(decl, start)

    def _preproc(self, tok: Token) -> A.Preproc:
        """preprocessor : '#version' | '#extension' (what transpile/preprocess.py passes on)"""
        word = tok.text[1:].strip().split(" ")[0] if len(tok.text) > 1 else ""
        if word not in ("version", "extension"):  # the rest the preprocessor consumed
            raise FormaError(f"'#{word}' cannot stand here", pos=tok.pos)
        return A.Preproc(tok.text, pos=tok.pos)

    def _precision(self) -> A.Precision:
        """precision_statement : 'precision' precision_qualifier type ';'"""
        self.expect("precision")
        p = self.next()
        if p.text not in PRECISIONS:
            raise self.error(f"expected a precision qualifier, found '{p.text}'", p)
        t = self._type_spec()
        self.expect(";", "after a precision statement")
        return A.Precision(p.text, t)

    def _qualifiers(self) -> list:
        """type_qualifier : (storage | precision | interpolation | invariant | layout)*"""
        quals = []
        while True:
            t = self.peek()
            if t.kind == "ident" and t.text in STORAGE:
                quals.append(self.next().text)
            elif self.at("layout"):
                quals.append(self._layout_qualifier())
            else:
                return quals

    def _layout_qualifier(self) -> str:
        """layout_qualifier : 'layout' '(' IDENT ('=' INTCONST)? (',' ...)* ')'"""
        self.expect("layout")
        self.expect("(")
        parts = []
        while not self.at(")"):
            name = self.next().text
            if self.accept("="):
                name += " = " + self.next().text
            parts.append(name)
            if not self.accept(","):
                break
        self.expect(")")
        return "layout(" + ", ".join(parts) + ")"

    def _type_spec(self) -> A.TypeSpec:
        """type_specifier : (basic_type | struct_specifier | TYPE_NAME) ('[' expr? ']')?"""
        tok = self.peek()
        if self.at("struct"):
            spec = self._struct()
            t = A.TypeSpec(spec.name, struct=spec, pos=tok.pos)
        elif tok.kind == "ident" and (tok.text in BASIC_TYPES or tok.text in self.structs):
            self.next()
            t = A.TypeSpec(tok.text, pos=tok.pos)
        else:
            if tok.kind == "ident" and tok.text in REFUSED:
                raise self.error(f"'{tok.text}' is not a type the FORMA front end carries "
                                 "(reserved or unsupported in a FORMA plate)")
            raise self.error(f"expected a type, found {self.describe()}")
        if self.at("["):
            self.next()
            if self.accept("]"):
                t.unsized_array = True
            else:
                t.array = self._conditional()
                self.expect("]")
        return t

    def _struct(self) -> A.StructSpec:
        """struct_specifier : 'struct' IDENT '{' (precision? type declarator_list ';')+ '}'"""
        self.expect("struct")
        name = self.ident("a struct name").text
        self.expect("{")
        fields = []
        while not self.at("}"):
            start = self.begin()
            precision = next((q for q in ("highp", "mediump", "lowp") if self.accept(q)), None)
            ftype = self._type_spec()
            names = [self._declarator(allow_init=False, field=True)]
            while self.accept(","):
                names.append(self._declarator(allow_init=False, field=True))
            self.expect(";", "after a struct field")
            f = A.Field(ftype, names, precision=precision)
            self.finish(f, start)
            fields.append(f)
        self.expect("}")
        self.structs.add(name)
        return A.StructSpec(name, fields)

    def _declarator(self, allow_init: bool = True, field: bool = False) -> A.Declarator:
        """declarator : IDENT ('[' expr? ']')? ('=' initializer)?; a struct's field may be
        named like a struct (`material material;`): its names are the struct's own."""
        t = self.peek()
        if self.hidden and t.kind == "ident" and t.text in self.structs and self.is_type_name(t.text):
            self.hidden[-1].add(t.text)  # hides the struct's name from here to the block's end
        if field and t.kind == "ident" and t.text in self.structs:
            tok = self.next()
        else:
            tok = self.ident("a variable name")
        d = A.Declarator(tok.text, pos=tok.pos)
        if self.accept("["):
            if self.accept("]"):
                d.unsized = True  # sized by its initialiser (ES 3.00 4.1.9)
            else:
                d.array = self._conditional()
                self.expect("]")
        if allow_init and self.accept("="):
            d.init = self._assignment()
        return d

    def _declarators(self, quals: list, type_: A.TypeSpec) -> A.VarDecl:
        """init_declarator_list : type (declarator (',' declarator)*)?"""
        decls = []
        if not self.at(";"):
            decls.append(self._declarator())
            while self.accept(","):
                decls.append(self._declarator())
        return A.VarDecl(quals, type_, decls, pos=type_.pos)

    def _function(self, quals: list, ret: A.TypeSpec) -> A.FunctionDef:
        """function_definition : type IDENT '(' (param (',' param)*)? ')' (block | ';')"""
        name = self.ident("a function name")
        self.expect("(")
        params = []
        if self.at("void") and self.at(")", 1):
            self.next()
        self.hidden.append(set())  # a parameter named like a struct hides it in the body
        try:
            while not self.at(")"):
                params.append(self._param())
                if not self.accept(","):
                    break
            self.expect(")", "to close the parameter list")
            fn = A.FunctionDef(ret, name.text, params, ret_quals=quals, pos=name.pos)
            if self.accept(";"):
                return fn
            fn.body = self._block()
            return fn
        finally:
            self.hidden.pop()

    def _param(self) -> A.Param:
        """param : qualifier* type IDENT? ('[' expr ']')?"""
        tok = self.peek()
        quals = self._qualifiers()
        t = self._type_spec()
        p = A.Param(quals, t, pos=tok.pos)
        if self.peek().kind == "ident" and not self.at(","):
            n = self.peek().text
            if n in self.structs and self.is_type_name(n):  # `inout rng rng`: the name
                self.hidden[-1].add(n)
            p.name = self.ident("a parameter name").text
            if self.accept("["):
                p.array = self._conditional()
                self.expect("]")
        return p

    # ---- statements ------------------------------------------------------------------
    def _block(self) -> A.Block:
        """compound_statement : '{' statement* '}'"""
        open_ = self.expect("{")
        stmts = []
        self.hidden.append(set())
        while not self.at("}"):
            if self.peek().kind == "eof":
                raise self.error("expected '}' to close the block opened at line "
                                 f"{open_.pos.line}, found end of file")
            stmts.append(self._statement())
        self.hidden.pop()
        close = self.peek()
        end_comments, close.comments = close.comments, []
        self.next()
        return A.Block(stmts, inline=open_.pos.line == close.pos.line and A.one_line(stmts),
                       end_comments=end_comments, pos=open_.pos)

    def _statement(self) -> A.Stmt:
        """statement : block | if | for | while | do | switch | case | jump | declaration
                     | expression ';' | ';'"""
        start = self.begin()
        tok = start[0]
        word = tok.text if tok.kind == "ident" else None
        handler = {
            "if": self._if, "for": self._for, "while": self._while, "do": self._do,
            "switch": self._switch, "case": self._case, "default": self._case,
            "return": self._return, "break": self._jump, "continue": self._jump,
            "discard": self._jump,
        }.get(word)
        if self.at("{"):
            node = self._block()
        elif handler:
            node = handler()
        elif self.at(";"):
            self.next()
            node = A.Empty()
        elif self._starts_declaration():
            node = A.DeclStmt(self._local_declaration())
            self.expect(";", "after a declaration")
        else:
            node = A.ExprStmt(self._expression())
            self.expect(";", "after an expression")
        return self.finish(node, start)

    def _starts_declaration(self) -> bool:
        t = self.peek()
        if t.kind != "ident":
            return False
        if t.text in STORAGE or t.text == "struct" or t.text == "precision":
            return True
        if not self.is_type_name(t.text):
            return False
        k = 1
        if self.at("[", k):  # float[3] a;  vs  float[3](...)
            depth = 0
            while True:
                tt = self.peek(k)
                if tt.text == "[":
                    depth += 1
                elif tt.text == "]":
                    depth -= 1
                    if depth == 0:
                        break
                elif tt.kind == "eof":
                    return False
                k += 1
            k += 1
        return self.peek(k).kind == "ident"

    def _local_declaration(self) -> A.VarDecl:
        quals = self._qualifiers()
        return self._declarators(quals, self._type_spec())

    def _sub_statement(self, after: Token) -> tuple[A.Stmt, bool]:
        nxt = self.peek()
        body = self._statement()
        return body, nxt.pos.line == after.pos.line

    def _if(self) -> A.If:
        """selection : 'if' '(' expr ')' statement ('else' statement)?"""
        self.expect("if")
        self.expect("(")
        cond = self._expression()
        close = self.expect(")", "to close the condition")
        then, same = self._sub_statement(close)
        other = None
        if self.at("else"):
            self.next()
            other = self._statement()
        return A.If(cond, then, other, same_line=same)

    def _for(self) -> A.For:
        """iteration : 'for' '(' (declaration | expr)? ';' expr? ';' expr? ')' statement"""
        self.expect("for")
        self.expect("(")
        init = None
        if not self.at(";"):
            start = self.begin()
            if self._starts_declaration():
                init = A.DeclStmt(self._local_declaration())
            else:
                init = A.ExprStmt(self._expression())
            init.pos = start[0].pos
        self.expect(";")
        cond = None if self.at(";") else self._expression()
        self.expect(";")
        step = None if self.at(")") else self._expression()
        close = self.expect(")")
        body, same = self._sub_statement(close)
        return A.For(init, cond, step, body, same_line=same)

    def _while(self) -> A.While:
        """iteration : 'while' '(' expr ')' statement"""
        self.expect("while")
        self.expect("(")
        cond = self._expression()
        close = self.expect(")")
        body, same = self._sub_statement(close)
        return A.While(cond, body, same_line=same)

    def _do(self) -> A.DoWhile:
        """iteration : 'do' statement 'while' '(' expr ')' ';'"""
        self.expect("do")
        body = self._statement()
        self.expect("while", "after the body of a do loop")
        self.expect("(")
        cond = self._expression()
        self.expect(")")
        self.expect(";")
        return A.DoWhile(body, cond)

    def _switch(self) -> A.Switch:
        """selection : 'switch' '(' expr ')' compound_statement"""
        self.expect("switch")
        self.expect("(")
        e = self._expression()
        self.expect(")")
        return A.Switch(e, self._block())

    def _case(self) -> A.Case:
        """case_label : 'case' expr ':' | 'default' ':'"""
        if self.next().text == "default":
            self.expect(":")
            return A.Case(None)
        v = self._expression()
        self.expect(":", "after a case label")
        return A.Case(v)

    def _return(self) -> A.Return:
        """jump : 'return' expr? ';'"""
        self.expect("return")
        v = None if self.at(";") else self._expression()
        self.expect(";", "after return")
        return A.Return(v)

    def _jump(self) -> A.Stmt:
        """jump : 'break' ';' | 'continue' ';' | 'discard' ';'"""
        word = self.next().text
        self.expect(";", f"after {word}")
        return {"break": A.Break, "continue": A.Continue, "discard": A.Discard}[word]()

    # ---- expressions -----------------------------------------------------------------
    def _expression(self) -> A.Expr:
        """expression : assignment (',' assignment)*"""
        e = self._assignment()
        while self.at(","):
            tok = self.next()
            e = A.Comma(e, self._assignment(), pos=tok.pos)
        return e

    def _assignment(self) -> A.Expr:
        """assignment : conditional (assign_op assignment)?"""
        left = self._conditional()
        tok = self.peek()
        if tok.kind == "punct" and tok.text in ASSIGN_OPS:
            self.next()
            return A.Assign(tok.text, left, self._assignment(), pos=tok.pos)
        return left

    def _conditional(self) -> A.Expr:
        """conditional : binary ('?' expression ':' assignment)?"""
        cond = self._binary(0)
        if self.at("?"):
            tok = self.next()
            then = self._expression()
            self.expect(":", "in a ?: expression")
            return A.Ternary(cond, then, self._assignment(), pos=tok.pos)
        return cond

    def _binary(self, level: int) -> A.Expr:
        """binary : binary OP binary, by the precedence table BINARY_PREC"""
        if level == len(BINARY_PREC):
            return self._unary()
        left = self._binary(level + 1)
        while self.peek().kind == "punct" and self.peek().text in BINARY_PREC[level]:
            tok = self.next()
            right = self._binary(level + 1)
            left = A.Binary(tok.text, left, right, wrap=tok.newline_before, pos=tok.pos)
        return left

    def _unary(self) -> A.Expr:
        """unary : ('+' | '-' | '!' | '~' | '++' | '--') unary | postfix"""
        tok = self.peek()
        if tok.kind == "punct" and tok.text in ("+", "-", "!", "~", "++", "--"):
            self.next()
            return A.Unary(tok.text, self._unary(), pos=tok.pos)
        return self._postfix()

    def _postfix(self) -> A.Expr:
        """postfix : primary ('[' expr ']' | '.' IDENT | '.' 'length' '(' ')' | '++' | '--')*"""
        e = self._primary()
        while True:
            tok = self.peek()
            if self.at("["):
                self.next()
                e = A.Index(e, self._expression(), pos=tok.pos)
                self.expect("]")
            elif self.at("."):
                self.next()
                name = self.next()
                if name.kind != "ident":
                    raise self.error(f"expected a field or swizzle after '.', found '{name.text}'", name)
                if self.at("("):
                    self.next()
                    self.expect(")", "(a method takes no arguments)")
                    e = A.Method(e, name.text, pos=name.pos)
                else:
                    e = A.Member(e, name.text, pos=name.pos)
            elif tok.kind == "punct" and tok.text in ("++", "--"):
                self.next()
                e = A.Postfix(tok.text, e, pos=tok.pos)
            else:
                return e

    def _primary(self) -> A.Expr:
        """primary : literal | IDENT | call | constructor | '(' expression ')'"""
        tok = self.peek()
        if tok.kind in ("int", "uint", "float"):
            self.next()
            return A.Literal(tok.kind, tok.text, pos=tok.pos)
        if self.at("("):
            self.next()
            inner = self._expression()
            self.expect(")", "to close '('")
            return A.Paren(inner, pos=tok.pos)
        if tok.kind != "ident":
            raise self.error(f"expected an expression, found {self.describe()}")
        if tok.text in ("true", "false"):
            self.next()
            return A.Literal("bool", tok.text, pos=tok.pos)
        if self.is_type_name(tok.text):
            return self._constructor()
        name = self.ident("an expression")
        if self.at("("):
            return A.Call(name.text, self._arguments(), pos=name.pos)
        return A.Ident(name.text, pos=name.pos)

    def _constructor(self) -> A.Call:
        """constructor : type_specifier '(' arguments ')'"""
        tok = self.peek()
        t = self._type_spec()
        if t.struct is not None:
            raise self.error("a struct cannot be declared inside an expression", tok)
        if not self.at("("):
            raise self.error(f"expected '(' after the type '{t.name}' in an expression")
        arr = t if (t.array is not None or t.unsized_array) else None
        return A.Call(t.name, self._arguments(), array_ctor=arr, pos=tok.pos)

    def _arguments(self) -> list:
        """arguments : '(' ('void' | assignment (',' assignment)*)? ')'"""
        self.expect("(")
        args = []
        if self.at("void") and self.at(")", 1):
            self.next()
        while not self.at(")"):
            args.append(self._assignment())
            if not self.accept(","):
                break
            args[-1].after = self._same_line()  # `0.2126,  // red`: the argument's
        if args and self.at(")"):
            args[-1].after = self._same_line()  # the last one's stands before the `)`
        self.expect(")", "to close the argument list")
        return args

    def _same_line(self) -> list:
        """The comments before the next token that are on the line before it."""
        tok = self.peek()
        mine = [c for c in tok.comments if not c.own_line]
        tok.comments = [c for c in tok.comments if c.own_line]
        return mine


def parse(src: str, keep_constants: bool = True) -> A.Unit:
    """The unit, preprocessed: with keep_constants, a constant object-like macro is a
    const declaration (what the ports print); without, every macro is expanded."""
    return Parser(src, keep_constants).parse()
