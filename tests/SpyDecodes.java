// Decodes every message of an lcm-logger file as lcm-spy does: the type found by its fingerprint in
// lcm-spy's own type database (lcm.spy.LCMTypeDatabase, which scans the CLASSPATH for LCM types),
// then the message decoded by that class. Prints each channel's type and count; exits 1 if any
// channel carried a message whose type lcm-spy does not know or that does not decode.
//   java -cp lcm.jar:poleguard_lcmtypes_java.jar:DIR SpyDecodes LOG CHANNEL...
import java.io.ByteArrayInputStream;
import java.io.DataInputStream;
import java.util.Map;
import java.util.TreeMap;

public class SpyDecodes {
  public static void main(String[] args) throws Exception {
    lcm.spy.LCMTypeDatabase types = new lcm.spy.LCMTypeDatabase();
    lcm.logging.Log log = new lcm.logging.Log(args[0], "r");
    Map<String, String> typeOf = new TreeMap<>();
    Map<String, Integer> decoded = new TreeMap<>(), undecodable = new TreeMap<>();
    while (true) {
      lcm.logging.Log.Event e;
      try {
        e = log.readNext();
      } catch (java.io.EOFException end) {
        break;
      }
      long fingerprint = new DataInputStream(new ByteArrayInputStream(e.data)).readLong();
      Class<?> cls = types.getClassByFingerprint(fingerprint);
      boolean ok = false;
      if (cls != null) {
        try {
          cls.getConstructor(byte[].class).newInstance((Object) e.data);
          ok = true;
          typeOf.put(e.channel, cls.getName());
        } catch (Exception failed) {
          ok = false;
        }
      }
      (ok ? decoded : undecodable).merge(e.channel, 1, Integer::sum);
    }
    int failures = 0;
    for (int i = 1; i < args.length; ++i) {
      String channel = args[i];
      int good = decoded.getOrDefault(channel, 0), bad = undecodable.getOrDefault(channel, 0);
      boolean ok = good > 0 && bad == 0;
      System.out.printf("%s: %s %d decoded as %s, %d undecodable%n", ok ? "ok" : "FAILED", channel, good,
                        typeOf.getOrDefault(channel, "nothing"), bad);
      if (!ok) ++failures;
    }
    for (String channel : undecodable.keySet())
      if (!typeOf.containsKey(channel)) System.out.printf("FAILED: %s never decoded%n", channel);
    System.exit(failures == 0 && undecodable.isEmpty() ? 0 : 1);
  }
}
