/* MPI call and byte counter for examples/benchmark/scaling.py (issue 19).

   A PMPI interposer: preloaded into every rank (mpirun -x
   LD_PRELOAD=libmpicount.so), it counts the point-to-point messages a rank
   sends and their bytes, and the collective calls, then passes each call on
   to the MPI library unchanged. scaling.py reads and resets the counters
   through ctypes (mpicount_read, mpicount_reset) around the timed run, so
   that the model's message and byte counts are checked against what LAMMPS
   and the plugin really send.

   Build: mpicc -O2 -shared -fPIC -o libmpicount.so mpicount.c
   (scaling.py does this into a temporary folder). */

#include <mpi.h>
#include <string.h>

enum { SENDS, SEND_BYTES, ALLREDUCE, ALLREDUCE_BYTES, OTHER_COLL, NCOUNT };
static long long counts[NCOUNT];

static long long bytes_of(int count, MPI_Datatype type)
{
  int size = 0;
  PMPI_Type_size(type, &size);
  return (long long) count * size;
}

static void sent(int dest, int count, MPI_Datatype type)
{
  if (dest == MPI_PROC_NULL) return;
  counts[SENDS]++;
  counts[SEND_BYTES] += bytes_of(count, type);
}

void mpicount_reset(void) { memset(counts, 0, sizeof(counts)); }

void mpicount_read(long long *out) { memcpy(out, counts, sizeof(counts)); }

int mpicount_size(void) { return NCOUNT; }

int MPI_Send(const void *buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm)
{
  sent(dest, count, type);
  return PMPI_Send(buf, count, type, dest, tag, comm);
}

int MPI_Isend(const void *buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm,
              MPI_Request *req)
{
  sent(dest, count, type);
  return PMPI_Isend(buf, count, type, dest, tag, comm, req);
}

int MPI_Rsend(const void *buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm)
{
  sent(dest, count, type);
  return PMPI_Rsend(buf, count, type, dest, tag, comm);
}

int MPI_Sendrecv(const void *sbuf, int scount, MPI_Datatype stype, int dest, int stag, void *rbuf,
                 int rcount, MPI_Datatype rtype, int source, int rtag, MPI_Comm comm, MPI_Status *st)
{
  sent(dest, scount, stype);
  return PMPI_Sendrecv(sbuf, scount, stype, dest, stag, rbuf, rcount, rtype, source, rtag, comm, st);
}

int MPI_Allreduce(const void *sbuf, void *rbuf, int count, MPI_Datatype type, MPI_Op op, MPI_Comm comm)
{
  counts[ALLREDUCE]++;
  counts[ALLREDUCE_BYTES] += bytes_of(count, type);
  return PMPI_Allreduce(sbuf, rbuf, count, type, op, comm);
}

int MPI_Bcast(void *buf, int count, MPI_Datatype type, int root, MPI_Comm comm)
{
  counts[OTHER_COLL]++;
  return PMPI_Bcast(buf, count, type, root, comm);
}

int MPI_Barrier(MPI_Comm comm)
{
  counts[OTHER_COLL]++;
  return PMPI_Barrier(comm);
}

int MPI_Allgather(const void *sbuf, int scount, MPI_Datatype stype, void *rbuf, int rcount,
                  MPI_Datatype rtype, MPI_Comm comm)
{
  counts[OTHER_COLL]++;
  return PMPI_Allgather(sbuf, scount, stype, rbuf, rcount, rtype, comm);
}

int MPI_Reduce(const void *sbuf, void *rbuf, int count, MPI_Datatype type, MPI_Op op, int root,
               MPI_Comm comm)
{
  counts[OTHER_COLL]++;
  return PMPI_Reduce(sbuf, rbuf, count, type, op, root, comm);
}

int MPI_Scan(const void *sbuf, void *rbuf, int count, MPI_Datatype type, MPI_Op op, MPI_Comm comm)
{
  counts[OTHER_COLL]++;
  return PMPI_Scan(sbuf, rbuf, count, type, op, comm);
}
