package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import java.io.FilterReader;
import java.io.IOException;
import java.io.Reader;
import java.util.Locale;

/**
 * A state machine over the bytes (or characters) of a document, in front of the XML parser, that
 * refuses what the parser would otherwise buffer whole or print about:
 *
 * <ul>
 *   <li>a {@code <!DOCTYPE} in the prolog. The reader refuses every DOCTYPE anyway, but the JDK
 *       parser first scans a DOCTYPE's internal subset, and when the document ends inside it (e.g.
 *       the 15 bytes {@code <!DOCTYPE gpx [}) it prints {@code
 *       com.sun.org.apache.xerces.internal.impl.XMLEntityScanner$1} on stdout before failing (found
 *       by the fuzzer);
 *   <li>a comment, processing instruction, start tag (its attributes together) or CDATA section
 *       longer than its {@link ReadLimits} bound: the JDK parser hands each of them over only once it
 *       holds it whole in memory (a 100 MB comment is an {@link OutOfMemoryError} in a 256 MB heap
 *       within two seconds), so the bound must hold before the parser sees the bytes;
 *   <li>a document longer than {@link ReadLimits#maxDocumentBytes()}.
 * </ul>
 *
 * <p>Element text is left to the parser, which streams it in chunks of at most 16 K characters. The
 * guard keeps the line and column (in characters: UTF-8 continuation bytes do not count) of every
 * construct's {@code <}, which its refusals name. Works on bytes of ASCII-compatible encodings
 * (UTF-8: multi-byte sequences never match markup) and on characters.
 */
final class MarkupGuard {

    /** The refusal, as the parser's DOCTYPE check words it. */
    static final String MESSAGE = "DOCTYPE declarations are refused (no DTD, no external or internal entities)";

    private static final String DOCTYPE = "<!DOCTYPE";
    private static final String CDATA_OPEN = "<![CDATA[";

    private static final int OUT = 0;
    private static final int LT = 1;
    private static final int BANG = 2;
    private static final int DASH = 3;
    private static final int COMMENT = 4;
    private static final int COMMENT_DASH = 5;
    private static final int COMMENT_DASH_DASH = 6;
    private static final int PI = 7;
    private static final int PI_QUESTION = 8;
    private static final int DOC = 9;
    private static final int CDATA_START = 10;
    private static final int CDATA = 11;
    private static final int CDATA_BRACKET = 12;
    private static final int CDATA_BRACKET_BRACKET = 13;
    private static final int TAG = 14;
    private static final int TAG_QUOTED = 15;

    private final ReadLimits limits;
    private final String unit;
    private final boolean utf8;

    private int state = OUT;
    private int matched;
    private int quote;
    private boolean rootSeen;
    private int line = 1;
    private int column = 1;
    private int markupLine;
    private int markupColumn;
    /** Bytes of the current construct so far, from its {@code <}. */
    private long run;
    /** The bound of the current construct, or {@code Long.MAX_VALUE} while it is not known yet. */
    private long runLimit = Long.MAX_VALUE;

    private long total;

    /** Characters (UTF-8: bytes but continuation bytes) of the current text run, outside markup. */
    private long textRun;
    /** The bound of one text run: {@value #TEXT_RUN_FACTOR} × the text limit. */
    private final long textRunLimit;
    /** Where the current text run starts. */
    private int textLine = 1;

    private int textColumn = 1;

    /**
     * A text run (the characters between two markups) past this many times {@link
     * ReadLimits#maxTextChars()} is refused wherever it is: the reader's own cap counts the decoded
     * characters of the text it keeps (references count one), but a StAX parser may buffer a whole
     * text before handing it over (Aalto does), so the run must be bounded before the parser sees
     * it. Twice, so that the reader's exact cap, not this one, refuses the text of an element unless
     * more than half of it is references.
     */
    static final int TEXT_RUN_FACTOR = 2;

    /** A refused DOCTYPE, with where it starts. */
    static final class DoctypeRefused extends Utf8Input.MalformedUtf8Exception {
        private static final long serialVersionUID = 1L;

        /** The line and column of the {@code <} of {@code <!DOCTYPE}. */
        final int line;

        /** The column. */
        final int column;

        DoctypeRefused(int line, int column) {
            super(MESSAGE);
            this.line = line;
            this.column = column;
        }
    }

    /**
     * A limit passed. A plain {@link IOException} on purpose: the JDK parser passes it through
     * silently (nested in its {@code XMLStreamException}); the reader turns it into a {@link
     * LimitExceededException}.
     */
    static final class LimitRefused extends IOException {
        private static final long serialVersionUID = 1L;

        private final String unit;
        private final long count;
        private final long limit;
        private final String limitName;
        private final int line;
        private final int column;

        LimitRefused(String unit, long count, long limit, String limitName, int line, int column) {
            super(unit + " past " + limitName);
            this.unit = unit;
            this.count = count;
            this.limit = limit;
            this.limitName = limitName;
            this.line = line;
            this.column = column;
        }

        /**
         * @param source the source's name, may be {@code null}
         * @return the refusal as the reader throws it
         */
        LimitExceededException toException(String source) {
            LimitExceededException e = LimitExceededException.ofRead(
                    source,
                    unit,
                    count,
                    true,
                    limit,
                    limitName,
                    String.format(Locale.ROOT, "line %d, column %d", line, column));
            e.initCause(this);
            return e;
        }
    }

    /**
     * @param limits the bounds
     * @param utf8 whether {@link #accept} sees UTF-8 bytes (else characters)
     */
    MarkupGuard(ReadLimits limits, boolean utf8) {
        this.limits = limits;
        this.utf8 = utf8;
        this.unit = utf8 ? "bytes" : "characters";
        this.textRunLimit = (long) TEXT_RUN_FACTOR * limits.maxTextChars();
    }

    /** @return the line of the next byte (or character) */
    int line() {
        return line;
    }

    /** @return the column (in characters) of the next byte (or character) */
    int column() {
        return column;
    }

    /**
     * @param c the next byte (0–255) or character
     * @throws IOException {@link DoctypeRefused} at a {@code <!DOCTYPE} in the prolog, {@link
     *     LimitRefused} past a limit
     */
    void accept(int c) throws IOException {
        if (++total > limits.maxDocumentBytes()) {
            throw documentTooLong();
        }
        step(c);
    }

    private LimitRefused documentTooLong() {
        return new LimitRefused(
                unit + " in one document",
                total,
                limits.maxDocumentBytes(),
                "ReadLimits.maxDocumentBytes",
                line,
                column);
    }

    /**
     * As {@link #accept} for every byte of {@code b[off, off + len)} (UTF-8 bytes): the states that
     * hold most of a document (text, tags, quoted values) are scanned in tight loops up to the next
     * byte that matters.
     *
     * @throws IOException as {@link #accept}
     */
    void acceptAll(byte[] b, int off, int len) throws IOException {
        long room = limits.maxDocumentBytes() - total;
        int end = len > room ? off + (int) Math.max(room, 0) : off + len;
        total += end - off;
        int i = off;
        while (i < end) {
            if (state == OUT) {
                long t = textRun;
                while (i < end) {
                    int c = b[i];
                    if (c == '<') {
                        break;
                    }
                    if (c == '\n') {
                        line++;
                        column = 1;
                        t++;
                    } else if (c >= -64) { // not a continuation byte (0x80-0xBF)
                        column++;
                        t++;
                    }
                    if (t > textRunLimit) {
                        textRun = t;
                        throw textTooLong();
                    }
                    i++;
                }
                textRun = t;
            } else if (state == TAG || state == TAG_QUOTED) {
                int stop = state == TAG ? -1 : quote;
                long limit = runLimit;
                long r = run;
                while (i < end) {
                    int c = b[i];
                    if (stop < 0 ? c == '>' || c == '"' || c == '\'' : c == stop) {
                        break;
                    }
                    if (++r > limit) {
                        run = r;
                        refuseRun();
                    }
                    if (c == '\n') {
                        line++;
                        column = 1;
                    } else if (c >= -64) {
                        column++;
                    }
                    i++;
                }
                run = r;
            }
            if (i < end) {
                step(b[i] & 0xFF);
                i++;
            }
        }
        if (end < off + len) {
            total++;
            throw documentTooLong();
        }
    }

    private void step(int c) throws IOException {
        int atLine = line;
        int atColumn = column;
        if (c == '\n') {
            line++;
            column = 1;
        } else if (!utf8 || (c & 0xC0) != 0x80) {
            column++;
        }
        if (state == OUT) {
            if (c == '<') {
                state = LT;
                markupLine = atLine;
                markupColumn = atColumn;
                run = 1;
                runLimit = Long.MAX_VALUE;
            } else if ((!utf8 || (c & 0xC0) != 0x80) && ++textRun > textRunLimit) {
                throw textTooLong();
            }
            return;
        }
        if (++run > runLimit) {
            refuseRun();
        }
        switch (state) {
            case LT -> {
                if (c == '?') {
                    enter(PI, limits.maxProcessingInstructionBytes());
                } else if (c == '!') {
                    state = BANG;
                } else {
                    if (c != '/') {
                        rootSeen = true;
                    }
                    enter(TAG, limits.maxAttributeBytes());
                }
            }
            case BANG -> {
                if (c == '-') {
                    state = DASH;
                } else if (c == 'D' && !rootSeen) {
                    state = DOC;
                    matched = 3;
                } else if (c == '[') {
                    state = CDATA_START;
                    matched = 3;
                } else {
                    enter(TAG, limits.maxAttributeBytes()); // malformed: the parser says so
                }
            }
            case DASH -> {
                if (c == '-') {
                    enter(COMMENT, limits.maxCommentBytes());
                } else {
                    enter(TAG, limits.maxAttributeBytes());
                }
            }
            case COMMENT -> state = c == '-' ? COMMENT_DASH : COMMENT;
            case COMMENT_DASH -> state = c == '-' ? COMMENT_DASH_DASH : COMMENT;
            case COMMENT_DASH_DASH -> state = c == '>' ? out() : c == '-' ? COMMENT_DASH_DASH : COMMENT;
            case PI -> state = c == '?' ? PI_QUESTION : PI;
            case PI_QUESTION -> state = c == '>' ? out() : c == '?' ? PI_QUESTION : PI;
            case DOC -> {
                if (c != DOCTYPE.charAt(matched)) {
                    enter(TAG, limits.maxAttributeBytes());
                } else if (++matched == DOCTYPE.length()) {
                    throw new DoctypeRefused(markupLine, markupColumn);
                }
            }
            case CDATA_START -> {
                if (c != CDATA_OPEN.charAt(matched)) {
                    enter(TAG, limits.maxAttributeBytes());
                } else if (++matched == CDATA_OPEN.length()) {
                    enter(CDATA, limits.maxTextChars());
                }
            }
            case CDATA -> state = c == ']' ? CDATA_BRACKET : CDATA;
            case CDATA_BRACKET -> state = c == ']' ? CDATA_BRACKET_BRACKET : CDATA;
            case CDATA_BRACKET_BRACKET -> state = c == '>' ? out() : c == ']' ? CDATA_BRACKET_BRACKET : CDATA;
            case TAG -> {
                if (c == '>') {
                    state = out();
                } else if (c == '"' || c == '\'') {
                    state = TAG_QUOTED;
                    quote = c;
                }
            }
            case TAG_QUOTED -> {
                if (c == quote) {
                    state = TAG;
                }
            }
            default -> throw new IllegalStateException("state " + state);
        }
    }

    /** @return {@link #OUT}, a text run starting here (just after a markup's {@code >}) */
    private int out() {
        textRun = 0;
        textLine = line;
        textColumn = column;
        return OUT;
    }

    private LimitRefused textTooLong() {
        return new LimitRefused(
                unit + " of text between two markups (at most " + TEXT_RUN_FACTOR + " × ReadLimits.maxTextChars)",
                textRun,
                textRunLimit,
                "ReadLimits.maxTextChars",
                textLine,
                textColumn);
    }

    private void enter(int newState, long limit) throws LimitRefused {
        state = newState;
        runLimit = limit;
        if (run > runLimit) {
            refuseRun();
        }
    }

    private void refuseRun() throws LimitRefused {
        String what;
        String name;
        long limit;
        switch (state) {
            case COMMENT, COMMENT_DASH, COMMENT_DASH_DASH -> {
                what = " in one comment";
                name = "ReadLimits.maxCommentBytes";
                limit = limits.maxCommentBytes();
            }
            case PI, PI_QUESTION -> {
                what = " in one processing instruction";
                name = "ReadLimits.maxProcessingInstructionBytes";
                limit = limits.maxProcessingInstructionBytes();
            }
            case CDATA, CDATA_BRACKET, CDATA_BRACKET_BRACKET -> {
                what = " in one CDATA section";
                name = "ReadLimits.maxTextChars";
                limit = limits.maxTextChars();
            }
            default -> {
                what = " in one tag (its attributes together)";
                name = "ReadLimits.maxAttributeBytes";
                limit = limits.maxAttributeBytes();
            }
        }
        throw new LimitRefused(unit + what, run, limit, name, markupLine, markupColumn);
    }

    /**
     * @param in the characters of a document
     * @param limits the bounds
     * @return the same characters, refusing a {@code <!DOCTYPE} in the prolog and what passes the
     *     limits
     */
    static Reader guard(Reader in, ReadLimits limits) {
        MarkupGuard guard = new MarkupGuard(limits, false);
        return new FilterReader(in) {
            @Override
            public int read() throws IOException {
                int c = in.read();
                if (c >= 0) {
                    guard.accept(c);
                }
                return c;
            }

            @Override
            public int read(char[] buf, int off, int len) throws IOException {
                int n = in.read(buf, off, len);
                for (int i = off; i < off + n; i++) {
                    guard.accept(buf[i]);
                }
                return n;
            }

            @Override
            public long skip(long n) throws IOException {
                char[] sink = new char[(int) Math.min(n, 8192)];
                int r = read(sink, 0, sink.length);
                return Math.max(r, 0);
            }

            @Override
            public boolean markSupported() {
                return false;
            }
        };
    }
}
