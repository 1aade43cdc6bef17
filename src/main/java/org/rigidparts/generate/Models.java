package org.rigidparts.generate;

/** The articulated objects of the test data. */
public final class Models {
    private Models() {
    }

    /**
     * A wooden artist's mannequin like the thesis's (4.2.2): torso, head, upper
     * arms, forearms with hands, thighs, shins with feet, joined by ball-joint
     * discs. The torso's x axis points to the head. Ten parts, nine joints.
     */
    public static ArticulatedModel puppet() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("puppet");
        int torso = b.root("torso", new Ellipse(0, 0, 80, 44, 0));
        b.child("head", torso, 88, 0, 0, 11, new Ellipse(38, 0, 32, 26, 0));
        for (int side = -1; side <= 1; side += 2) {
            String s = side < 0 ? "left" : "right";
            int upper = b.child("upper arm " + s, torso, 56, side * 40, 180 - side * 28, 12,
                    new Ellipse(50, 0, 42, 14, 0));
            b.child("forearm " + s, upper, 98, 0, 0, 11,
                    new Ellipse(40, 0, 34, 12, 0), new Ellipse(88, 0, 17, 11, 0));
        }
        for (int side = -1; side <= 1; side += 2) {
            String s = side < 0 ? "left" : "right";
            int thigh = b.child("thigh " + s, torso, -66, side * 26, 180 - side * 8, 14,
                    new Ellipse(58, 0, 50, 19, 0));
            b.child("shin " + s, thigh, 116, 0, 0, 12,
                    new Ellipse(50, 0, 42, 15, 0), new Ellipse(100, side * 10, 12, 22, 0));
        }
        return b.build();
    }

    /** A chain of {@code n} ellipses end to end, like the objects of thesis Table 3.1. */
    public static ArticulatedModel chain(int n) {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("chain" + n);
        int prev = b.root("link 1", new Ellipse(0, 0, 70, 26, 0));
        double jx = 80;
        for (int i = 2; i <= n; i++) {
            prev = b.child("link " + i, prev, jx, 0, 0, 14, new Ellipse(72, 0, 62, 22, 0));
            jx = 146;
        }
        return b.build();
    }

    /**
     * A desk lamp: a heavy base, two arms and a shade. Not human, a chain of
     * four parts of very different shapes.
     */
    public static ArticulatedModel lamp() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("lamp");
        int base = b.root("base", new Ellipse(0, 0, 70, 16, 0), new Ellipse(0, -22, 16, 14, 0));
        int lower = b.child("lower arm", base, 0, -42, -90, 12, new Ellipse(70, 0, 62, 9, 0));
        int upper = b.child("upper arm", lower, 138, 0, 60, 11, new Ellipse(62, 0, 54, 8, 0));
        b.child("shade", upper, 126, 0, 50, 12, new Ellipse(44, 0, 40, 28, 0), new Ellipse(20, 0, 16, 34, 0));
        return b.build();
    }
}
