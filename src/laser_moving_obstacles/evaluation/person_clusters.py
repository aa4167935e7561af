"""Foreground returns of one scan grouped into persons (or other objects): returns closer than a
leg's gap form a blob (a leg), and blobs whose centres all lie within a person's size of each
other form one person, so two legs are one person but two people a stride apart stay two."""
from dataclasses import dataclass

import numpy as np
from scipy.cluster.hierarchy import fcluster, linkage


@dataclass
class ClusterParameters:
    leg_gap: float = 0.15      # m, returns closer than this (single linkage) are one blob
    person_size: float = 0.7   # m, largest distance between the blob centres of one person
    min_beams: int = 3         # beams, fewer make no object (spurious returns, mixed pixels)


@dataclass
class Cluster:
    centre: np.ndarray   # the mean of its blobs' centres (between the legs), m
    beams: int           # returns on it
    members: np.ndarray  # indices of its returns in the points given


def linkage_labels(points, distance, method):
    """Labels 0..K-1 of agglomerative clustering cut at ``distance`` (scipy's linkage)."""
    if len(points) < 2:
        return np.zeros(len(points), dtype=int)
    return fcluster(linkage(points, method), distance, criterion='distance') - 1


def person_clusters(points, parameters=ClusterParameters()):
    """Clusters of the foreground ``points`` (N x 2, m) of one scan, each of min_beams or more.
    Blobs are grouped by complete linkage of their centres: legs 0.2-0.5 m apart join, while two
    people 0.8 m or more apart keep apart even when a leg of one is nearer a leg of the other."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    blobs = linkage_labels(points, parameters.leg_gap, 'single')
    blob_count = blobs.max() + 1 if len(blobs) else 0
    centres = np.array([points[blobs == b].mean(axis=0) for b in range(blob_count)]).reshape(-1, 2)
    persons = linkage_labels(centres, parameters.person_size, 'complete')
    clusters = []
    for person in range(persons.max() + 1 if len(persons) else 0):
        person_blobs = np.nonzero(persons == person)[0]
        members = np.nonzero(np.isin(blobs, person_blobs))[0]
        if len(members) >= parameters.min_beams:
            clusters.append(Cluster(centres[person_blobs].mean(axis=0), len(members), members))
    return clusters
