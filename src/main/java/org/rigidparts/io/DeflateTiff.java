package org.rigidparts.io;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

/**
 * Writes grey-scale stacks (8 or 16 bits) as multi-page TIFF with deflate
 * (ZIP) compression, one strip per page, and an ImageJ description so that
 * ImageJ and Fiji open them as stacks. Mostly-white hull images shrink about
 * a hundredfold, which keeps the committed test data small on disk.
 */
public final class DeflateTiff {
    private DeflateTiff() {
    }

    /** Each page is {@code width * height} values, row-major; {@code bits} is 8 or 16. */
    public static void write(File file, int width, int height, int bits, List<int[]> pages)
            throws IOException {
        if (bits != 8 && bits != 16) {
            throw new IllegalArgumentException("bits must be 8 or 16");
        }
        List<byte[]> strips = new ArrayList<>();
        for (int[] page : pages) {
            strips.add(deflate(page, bits));
        }
        String description = "ImageJ=1.54p\nimages=" + pages.size() + "\nslices=" + pages.size() + "\n";
        byte[] desc = (description + "\0").getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        out.writeBytes("MM");
        out.writeShort(42);
        int entries = 10;
        int ifdSize = 2 + entries * 12 + 4;
        // layout: header (8), description, then per page: IFD followed by its strip
        int offset = 8 + desc.length;
        int[] ifdOffsets = new int[pages.size()];
        int[] stripOffsets = new int[pages.size()];
        for (int p = 0; p < pages.size(); p++) {
            ifdOffsets[p] = offset;
            stripOffsets[p] = offset + ifdSize;
            offset = stripOffsets[p] + strips.get(p).length;
            offset += offset % 2; // IFDs start on a word boundary
        }
        out.writeInt(ifdOffsets[0]);
        out.write(desc);
        for (int p = 0; p < pages.size(); p++) {
            pad(out, ifdOffsets[p] - out.size());
            out.writeShort(entries);
            entry(out, 254, 4, 1, 0); // new subfile type
            entry(out, 256, 4, 1, width);
            entry(out, 257, 4, 1, height);
            entry(out, 258, 3, 1, bits);
            entry(out, 259, 3, 1, 8); // deflate
            entry(out, 262, 3, 1, 1); // black is zero
            entry(out, 270, 2, desc.length, 8); // ImageJ description
            entry(out, 273, 4, 1, stripOffsets[p]);
            entry(out, 278, 4, 1, height); // rows per strip
            entry(out, 279, 4, 1, strips.get(p).length);
            out.writeInt(p + 1 < pages.size() ? ifdOffsets[p + 1] : 0);
            out.write(strips.get(p));
        }
        out.flush();
        File dir = file.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create folder " + dir);
        }
        try (OutputStream os = Files.newOutputStream(file.toPath())) {
            bytes.writeTo(os);
        }
    }

    private static void pad(DataOutputStream out, int n) throws IOException {
        for (int i = 0; i < n; i++) {
            out.writeByte(0);
        }
    }

    /** A 12-byte IFD entry; SHORT values sit left-justified in the 4-byte field (big-endian). */
    private static void entry(DataOutputStream out, int tag, int type, int count, int value) throws IOException {
        out.writeShort(tag);
        out.writeShort(type);
        out.writeInt(count);
        if (type == 3 && count == 1) {
            out.writeShort(value);
            out.writeShort(0);
        } else {
            out.writeInt(value);
        }
    }

    private static byte[] deflate(int[] page, int bits) throws IOException {
        ByteArrayOutputStream bos = new ByteArrayOutputStream();
        try (DeflaterOutputStream z = new DeflaterOutputStream(bos, new Deflater(Deflater.BEST_COMPRESSION))) {
            for (int v : page) {
                if (bits == 16) {
                    z.write((v >> 8) & 0xff);
                }
                z.write(v & 0xff);
            }
        }
        return bos.toByteArray();
    }
}
